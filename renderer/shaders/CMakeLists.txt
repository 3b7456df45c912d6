# GLSL sources embedded into the binary: each *.glsl becomes a string in shaders.cpp (generated
# at configure time; editing a shader re-runs the configure step).
file(GLOB PERCEPT_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(PERCEPT_SHADER_TABLE "")
foreach(shader ${PERCEPT_SHADERS})
  get_filename_component(name ${shader} NAME_WE)
  file(READ ${shader} text)
  string(APPEND PERCEPT_SHADER_TABLE "    {\"${name}\", R\"glsl_(${text})glsl_\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${shader})
endforeach()
configure_file(shaders.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/shaders.cpp @ONLY)
target_sources(percept_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/shaders.cpp)
