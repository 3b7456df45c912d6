# libpercept_metrics: Metrics (GLCM, ACE, image quality, temporal coherence).
add_library(percept_metrics cli/register.cpp)
target_include_directories(percept_metrics PUBLIC include)
target_link_libraries(percept_metrics PUBLIC percept_core PRIVATE percept_warnings)
