# libpercept_metrics_temporal: the objective temporal measures (issue #10), apart from
# libpercept_metrics because they need OpenCV's optical flow and OpenImageIO: only
# percept-metrics-temporal (`percept metric temporal`) links them.
add_library(percept_metrics_temporal
  flow.cpp
  load.cpp
  flatness.cpp
  pops.cpp
  measure.cpp
  residual_variants.cpp
  output.cpp
  report_html.cpp
  temporal_command.cpp
  temporal_register.cpp)
target_include_directories(percept_metrics_temporal PUBLIC include)
target_link_libraries(percept_metrics_temporal
  PUBLIC percept_metrics opencv_core
  PRIVATE opencv_imgproc opencv_video opencv_optflow OpenImageIO::OpenImageIO
          nlohmann_json::nlohmann_json percept_warnings)
