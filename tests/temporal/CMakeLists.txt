# Tests of the objective temporal measures (metrics/temporal, docs/temporal-metrics.md).
percept_add_test(metrics_temporal_test LABELS unit
  SOURCES pops_test.cpp structure_tensor_test.cpp residual_variants_test.cpp report_test.cpp
  LIBS percept_metrics_temporal opencv_core opencv_imgproc)
target_include_directories(metrics_temporal_test PRIVATE ${PROJECT_SOURCE_DIR}/metrics/temporal)
percept_add_test(metrics_temporal_gl_test LABELS gl
  SOURCES temporal_gltest.cpp
  LIBS nlohmann_json::nlohmann_json)
percept_add_test(metrics_temporal_cli_test LABELS integration
  SOURCES temporal_cli_test.cpp
  LIBS opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json)
