# Tests that need an OpenGL context (label gl).
percept_add_test(render_methods_gl_test LABELS gl
  SOURCES methods_properties_gltest.cpp methods_npr_gabor_gltest.cpp methods_scenes_gltest.cpp
  LIBS percept_render opencv_core nlohmann_json::nlohmann_json)
target_include_directories(render_methods_gl_test PRIVATE ${PROJECT_SOURCE_DIR}/renderer
  ${PROJECT_SOURCE_DIR}/renderer/include)
