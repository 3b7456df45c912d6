# Unit tests of the render part (percept_add_test ... LABELS unit).
percept_add_test(render_patterns_test LABELS unit
  SOURCES gabor_noise_test.cpp fractalize_test.cpp gallery_test.cpp poisson_disk_test.cpp
  LIBS percept_render)
target_include_directories(render_patterns_test PRIVATE ${PROJECT_SOURCE_DIR}/renderer/include)
percept_add_test(render_fractalize_cli_test LABELS integration
  SOURCES fractalize_cli_test.cpp
  LIBS percept_render OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
percept_add_test(render_scene_unit_test LABELS unit
  SOURCES scene_unit_test.cpp projection_fixture_test.cpp LIBS percept_render)
target_include_directories(render_scene_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
percept_add_test(render_methods_test LABELS unit
  SOURCES methods_blend_test.cpp methods_similarity_test.cpp methods_advection_test.cpp
    methods_npr_splat_test.cpp
  LIBS percept_render)
target_include_directories(render_methods_test PRIVATE ${PROJECT_SOURCE_DIR}/renderer
  ${PROJECT_SOURCE_DIR}/renderer/include)
