# Benchmarks of the server part: a bounded loopback load test of `percept serve`
# (build/release/bench/server/server_load [--seconds S] [--levels 1,16,64,256]).
add_executable(server_load server_load.cpp load_loop.cpp)
target_compile_definitions(server_load PRIVATE
  PERCEPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PERCEPT_EXECUTABLE="$<TARGET_FILE:percept>")
target_link_libraries(server_load PRIVATE nlohmann_json::nlohmann_json Boost::headers
                      SQLite::SQLite3 Threads::Threads percept_warnings)
add_dependencies(server_load percept)
