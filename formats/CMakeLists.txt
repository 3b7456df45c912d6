# libpercept_formats: the contracts between the parts (docs/formats.md): the CSV codec, the
# stimulus manifest, the responses export, the analysis results, the version stamp, and the SVG
# plotting kit of the reports. It depends on core and header-only libraries only, so that every
# verb can use it without loading anything heavy.
add_library(percept_formats
  src/csv.cpp
  src/manifest.cpp
  src/method_labels.cpp
  src/results.cpp
  src/results_read.cpp
  src/responses.cpp
  src/svg.cpp)
target_include_directories(percept_formats PUBLIC include)
target_link_libraries(percept_formats
  PUBLIC percept_core nlohmann_json::nlohmann_json
  PRIVATE percept_warnings)
