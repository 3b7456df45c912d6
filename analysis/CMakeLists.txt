# libpercept_analysis: Analysis (ranking statistics and report).
add_library(percept_analysis cli/register.cpp)
target_include_directories(percept_analysis PUBLIC include)
target_link_libraries(percept_analysis PUBLIC percept_core PRIVATE percept_warnings)
