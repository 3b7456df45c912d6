# libpercept_server: Study server (HTTP, SQLite storage).
add_library(percept_server
  src/study/study.cpp
  src/study/validation.cpp
  src/storage/database.cpp
  src/admin/crypto.cpp
  src/http/message.cpp
  src/http/static_files.cpp
  src/http/http_server.cpp
  src/api/app.cpp
  src/api/dashboard_stats.cpp
  src/export/export.cpp
  src/serve.cpp
  cli/serve_command.cpp
  cli/export_command.cpp
  cli/register.cpp)
target_include_directories(percept_server PUBLIC include PRIVATE src)
target_compile_definitions(percept_server PRIVATE
  PERCEPT_DEFAULT_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
  BOOST_BEAST_USE_STD_STRING_VIEW)
target_link_libraries(percept_server
  PUBLIC percept_core
  PRIVATE percept_analysis percept_warnings Boost::headers SQLite::SQLite3 OpenSSL::Crypto
          Threads::Threads)

# The request-validation fuzzer (libFuzzer): only with clang, never in CI.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND PERCEPT_BUILD_FUZZERS)
  add_executable(percept_fuzz_answer fuzz/fuzz_answer.cpp)
  target_link_libraries(percept_fuzz_answer PRIVATE percept_server percept_warnings)
  target_compile_options(percept_fuzz_answer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(percept_fuzz_answer PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
