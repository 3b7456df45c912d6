# libpercept_render: Renderer (OpenGL scenes, methods, styles, output).
add_library(percept_render cli/register.cpp)
target_include_directories(percept_render PUBLIC include)
target_link_libraries(percept_render PUBLIC percept_core PRIVATE percept_warnings)
