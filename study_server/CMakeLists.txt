# libpercept_server: Study server (HTTP, SQLite storage).
add_library(percept_server cli/register.cpp)
target_include_directories(percept_server PUBLIC include)
target_link_libraries(percept_server PUBLIC percept_core PRIVATE percept_warnings)
