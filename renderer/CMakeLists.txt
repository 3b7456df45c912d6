# libpercept_render: Renderer (OpenGL scenes, methods, styles, output) and the CPU pattern
# sources (gallery, fractalization). Each subfolder adds its sources with target_sources.
add_library(percept_render
  cli/register.cpp cli/render_verb.cpp cli/fractalize_verb.cpp)
target_include_directories(percept_render PUBLIC include PRIVATE .)
target_link_libraries(percept_render PUBLIC percept_core percept_formats PRIVATE percept_warnings)
add_subdirectory(patterns)
add_subdirectory(gl)
add_subdirectory(shaders)
add_subdirectory(scene)
add_subdirectory(passes)
add_subdirectory(methods)
add_subdirectory(styles)
add_subdirectory(output)
add_subdirectory(pipeline)
add_subdirectory(export)
