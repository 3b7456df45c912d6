# Unit tests of the render part (percept_add_test ... LABELS unit).
percept_add_test(render_scene_unit_test LABELS unit
  SOURCES scene_unit_test.cpp projection_fixture_test.cpp LIBS percept_render)
target_include_directories(render_scene_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
