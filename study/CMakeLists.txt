# libpercept_study: a whole study from one config (`percept study build`). It joins the renderer
# (scenes, fractalization), the metrics (batch) and the server's study reader (validation), so
# it sits above those parts and below the executable.
add_library(percept_study
  src/study_config.cpp
  src/scene_variant.cpp
  src/protocol.cpp
  src/build.cpp
  src/external_files.cpp
  src/external_import.cpp
  src/external_items.cpp
  cli/study_verb.cpp
  cli/scene_export_verb.cpp)
# The renderer's output helpers (video encoding, file entries) for external methods' frames.
target_include_directories(percept_study PUBLIC include PRIVATE src ${PROJECT_SOURCE_DIR}/renderer)
target_link_libraries(percept_study
  PUBLIC percept_core percept_formats percept_render nlohmann_json::nlohmann_json
  PRIVATE percept_metrics percept_server percept_warnings)
