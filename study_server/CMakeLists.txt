# libpercept_task_kinds: the study definition and the task kinds, the files of src/study/kinds
# (one per kind, listed in its registry.cpp), each with its analysis hook. No database, HTTP or
# crypto library: percept-analysis links it for the hooks (docs/architecture.md).
file(GLOB PERCEPT_TASK_KINDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/study/kinds/*.cpp)
add_library(percept_task_kinds ${PERCEPT_TASK_KINDS} src/study/study.cpp)
target_include_directories(percept_task_kinds PUBLIC include PRIVATE src)
target_link_libraries(percept_task_kinds
  PUBLIC percept_core percept_formats nlohmann_json::nlohmann_json
  PRIVATE percept_analysis percept_warnings)

# libpercept_server: Study server (HTTP, storage behind store.hpp: SQLite built in, PostgreSQL).
add_library(percept_server
  src/study/validation.cpp
  src/study/client_reports.cpp
  src/study/assignment.cpp
  src/storage/store.cpp
  src/storage/sqlite_store.cpp
  src/storage/postgres_connection.cpp
  src/storage/postgres_store.cpp
  src/admin/crypto.cpp
  src/http/message.cpp
  src/http/static_files.cpp
  src/http/http_server.cpp
  src/http/fd_limit.cpp
  src/api/app.cpp
  src/api/blinding.cpp
  src/api/stimulus_catalogue.cpp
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
  PUBLIC percept_core percept_formats percept_task_kinds
  PRIVATE percept_analysis percept_warnings Boost::headers SQLite::SQLite3 PkgConfig::LIBPQ
          OpenSSL::Crypto
          Threads::Threads)

# The request-validation fuzzer (libFuzzer): only with clang and -DPERCEPT_BUILD_FUZZERS=ON,
# never in CI. The validation source is compiled into it so that libFuzzer sees its coverage.
option(PERCEPT_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND PERCEPT_BUILD_FUZZERS)
  add_executable(percept_fuzz_answer fuzz/fuzz_answer.cpp src/study/validation.cpp src/study/study.cpp
                 src/study/client_reports.cpp ${PERCEPT_TASK_KINDS})
  target_include_directories(percept_fuzz_answer PRIVATE include)
  target_link_libraries(percept_fuzz_answer PRIVATE percept_core percept_formats percept_analysis
                        nlohmann_json::nlohmann_json percept_warnings)
  target_compile_options(percept_fuzz_answer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(percept_fuzz_answer PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
