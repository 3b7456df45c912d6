# Unit tests of the metrics part (percept_add_test ... LABELS unit).
percept_add_test(metrics_reference_test LABELS unit
  SOURCES reference_test.cpp
  LIBS percept_metrics nlohmann_json::nlohmann_json)
percept_add_test(metrics_glcm_test LABELS unit
  SOURCES glcm_test.cpp
  LIBS percept_metrics)
target_include_directories(metrics_glcm_test PRIVATE ${PROJECT_SOURCE_DIR}/metrics)
percept_add_test(metrics_iqa_test LABELS unit
  SOURCES iqa_properties_test.cpp
  LIBS percept_metrics opencv_core opencv_imgproc opencv_quality)
percept_add_test(metrics_cli_test LABELS integration
  SOURCES cli_test.cpp
  LIBS percept_metrics OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
percept_add_test(metrics_vif_metrix_test LABELS unit
  SOURCES vif_metrix_test.cpp
  LIBS percept_metrics nlohmann_json::nlohmann_json)
# The test reads the internal spatial pyramid and sp5 taps directly.
target_include_directories(metrics_vif_metrix_test PRIVATE ${CMAKE_SOURCE_DIR}/metrics/iqa)
# read_luma's libpng and OpenEXR readers against the OpenImageIO reading they replaced.
percept_add_test(metrics_image_readers_test LABELS unit
  SOURCES image_readers_test.cpp
  LIBS percept_metrics OpenImageIO::OpenImageIO PNG::PNG)
