# libpercept_task_kinds: the study definition and the task kinds, the files of src/study/kinds
# (one per kind, listed in its registry.cpp), each with its analysis hook. No database, HTTP or
# crypto library: percept-analysis links it for the hooks (docs/architecture.md).
file(GLOB PERCEPT_TASK_KINDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/study/kinds/*.cpp)
add_library(percept_task_kinds ${PERCEPT_TASK_KINDS} src/study/study.cpp)
target_include_directories(percept_task_kinds PUBLIC include PRIVATE src)
target_link_libraries(percept_task_kinds
  PUBLIC percept_core percept_formats nlohmann_json::nlohmann_json
  PRIVATE percept_analysis percept_warnings)

# libpercept_server: Study server (HTTP, storage behind store.hpp: SQLite built in, PostgreSQL in
# a dlopen'ed module).
add_library(percept_server
  src/study/validation.cpp
  src/study/client_reports.cpp
  src/study/assignment.cpp
  src/storage/store.cpp
  src/storage/sqlite_store.cpp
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
  PRIVATE percept_analysis percept_warnings Boost::headers SQLite::SQLite3 OpenSSL::Crypto
          Threads::Threads)

# The PostgreSQL store, percept-store-postgresql.so beside the executables (build/release/cli;
# installed in libexec/percept): open_store dlopens it for a postgresql:// location, so that
# percept-server links no libpq. It links no percept library: its percept symbols resolve to
# those of the executable that loads it (ENABLE_EXPORTS there), so there is one scheme registry.
set(PERCEPT_POSTGRES_STORE_SOURCES src/storage/postgresql/postgres_store.cpp
    src/storage/postgresql/postgres_connection.cpp)
add_library(percept_store_postgresql MODULE ${PERCEPT_POSTGRES_STORE_SOURCES}
            src/storage/postgresql/module.cpp)
target_include_directories(percept_store_postgresql PRIVATE
  $<TARGET_PROPERTY:percept_server,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:percept_core,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(percept_store_postgresql PRIVATE PkgConfig::LIBPQ
                      nlohmann_json::nlohmann_json Threads::Threads percept_warnings)
set_target_properties(percept_store_postgresql PROPERTIES PREFIX "" OUTPUT_NAME
                      percept-store-postgresql LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli
                      CXX_VISIBILITY_PRESET hidden)
add_dependencies(percept_server percept_store_postgresql)  # whatever serves finds it built
install(TARGETS percept_store_postgresql LIBRARY DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/percept)
# The tests of the store itself use its classes directly: the same sources, linked in.
add_library(percept_store_postgresql_linked STATIC ${PERCEPT_POSTGRES_STORE_SOURCES})
target_include_directories(percept_store_postgresql_linked PUBLIC src/storage/postgresql)
target_link_libraries(percept_store_postgresql_linked PUBLIC percept_server PkgConfig::LIBPQ
                      PRIVATE percept_warnings)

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
