percept_add_test(cli_contract_tests LABELS integration
  SOURCES cli_contract_test.cpp
  LIBS nlohmann_json::nlohmann_json)
percept_add_test(external_report_tests LABELS integration
  SOURCES external_report_test.cpp
  LIBS percept_analysis nlohmann_json::nlohmann_json)
# The worked example of docs/external-methods.md, served to simulated observers (needs GL for
# the build and python3-numpy for the example's method). percept_simulation is defined in
# tests/simulation, added after this folder: CMake resolves the link at generation.
percept_add_test(external_method_example_test LABELS integration gl TIMEOUT 300
  SOURCES external_method_example_test.cpp
  LIBS percept_simulation)
target_compile_definitions(external_method_example_test PRIVATE
  PERCEPT_EXECUTABLE="$<TARGET_FILE:percept>")
# A study of external items only (files made in the test), served to simulated observers.
percept_add_test(external_items_study_test LABELS integration TIMEOUT 300
  SOURCES external_items_study_test.cpp
  LIBS percept_simulation percept_render percept_metrics)
# `cmake --install` and a tests-off configure, with the real CMake.
add_test(NAME build_layout
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/build_layout
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_layout_check.cmake)
set_tests_properties(build_layout PROPERTIES LABELS integration TIMEOUT 120)
# Which shared libraries --version, `stats kendall-w`, `metric psnr`, `serve` and `export` map
# (LD_DEBUG=files).
percept_add_test(startup_libraries_test LABELS integration
  SOURCES startup_libraries_test.cpp
  LIBS PNG::PNG percept_server)
