# OpenGL: a loader generated at build time by glad (every entry point comes from the active back
# end's GetProcAddress, so libGL is never linked), the context back ends and GL object wrappers.
set(PERCEPT_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${PERCEPT_GLAD_DIR}/src/gl.c ${PERCEPT_GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_GENERATOR} --quiet --reproducible --api gl:core=4.5 --out-path ${PERCEPT_GLAD_DIR} c
  COMMENT "Generating the OpenGL 4.5 core loader (glad)"
  VERBATIM)
add_library(percept_glad STATIC ${PERCEPT_GLAD_DIR}/src/gl.c)
target_include_directories(percept_glad SYSTEM PUBLIC ${PERCEPT_GLAD_DIR}/include)
set_target_properties(percept_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

target_sources(percept_render PRIVATE
  context.cpp osmesa_context.cpp egl_context.cpp glfw_window.cpp objects.cpp program.cpp
  readback.cpp)
target_link_libraries(percept_render PUBLIC percept_glad PRIVATE PkgConfig::OSMESA PkgConfig::EGL glfw)
