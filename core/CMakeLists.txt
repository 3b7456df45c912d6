# libpercept_core: what every part shares (errors, --json output, progress, logging, config
# loading, verb registration). It depends on no part.
add_library(percept_core
  src/cli.cpp
  src/companion.cpp
  src/config.cpp
  src/json_locate.cpp
  src/json_output.cpp
  src/log.cpp
  src/progress.cpp
  src/run_main.cpp
  src/sha256.cpp
  ${PERCEPT_VERSION_CPP})
add_dependencies(percept_core percept_version_stamp)
target_include_directories(percept_core PUBLIC include)
target_link_libraries(percept_core
  PUBLIC nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE OpenSSL::Crypto ${CMAKE_DL_LIBS} percept_warnings)
# Where companion_path finds the part executables and modules in the build tree, for the test
# programs that live elsewhere in it.
set_source_files_properties(src/companion.cpp PROPERTIES
  COMPILE_DEFINITIONS PERCEPT_BUILD_COMPANION_DIR="${PROJECT_BINARY_DIR}/cli")
