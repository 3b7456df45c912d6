# Benchmarks of the render part.
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE percept_render benchmark::benchmark percept_warnings)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
target_compile_definitions(render_bench PRIVATE PERCEPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
