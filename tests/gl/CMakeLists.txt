# Tests that need an OpenGL context (label gl). They run on OSMesa (llvmpipe) in CI.
percept_add_test(render_gl_test LABELS gl
  SOURCES context_gltest.cpp gbuffer_gltest.cpp motion_vectors_gltest.cpp
  LIBS percept_render)
target_include_directories(render_gl_test PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
percept_add_test(render_cli_gl_test LABELS gl SOURCES render_cli_gltest.cpp LIBS nlohmann_json::nlohmann_json)
percept_add_test(render_methods_gl_test LABELS gl
  SOURCES methods_properties_gltest.cpp methods_npr_gabor_gltest.cpp methods_scenes_gltest.cpp
    gbuffer_precision_gltest.cpp styles_pixels_gltest.cpp methods_same_pattern_gltest.cpp
    methods_orientation_gltest.cpp methods_advection_gltest.cpp methods_dynamic_2d_gltest.cpp
  LIBS percept_render opencv_core nlohmann_json::nlohmann_json)
target_include_directories(render_methods_gl_test PRIVATE ${PROJECT_SOURCE_DIR}/renderer
  ${PROJECT_SOURCE_DIR}/renderer/include)
percept_add_test(study_build_gl_test LABELS gl integration SOURCES study_build_gltest.cpp
  LIBS nlohmann_json::nlohmann_json)
percept_add_test(scene_export_gl_test LABELS gl SOURCES scene_export_gltest.cpp
  LIBS percept_render OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
target_include_directories(scene_export_gl_test PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
percept_add_test(scene_export_cli_gl_test LABELS gl integration SOURCES scene_export_cli_gltest.cpp
  LIBS nlohmann_json::nlohmann_json)
percept_add_test(external_methods_gl_test LABELS gl integration SOURCES external_methods_gltest.cpp
  LIBS percept_render percept_metrics nlohmann_json::nlohmann_json)
