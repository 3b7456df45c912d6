# Tests of the server part. Unit tests (label unit) use the library directly; the integration
# tests (label integration) run `percept serve` on ephemeral loopback ports with synthetic
# studies made by make_test_study.sh (ffmpeg lavfi test sources).
percept_add_test(server_unit_test LABELS unit
  SOURCES validation_test.cpp static_files_test.cpp storage_test.cpp study_templates_test.cpp
    store_conformance_sqlite_test.cpp forced_choice_test.cpp export_golden_test.cpp
  LIBS percept_server SQLite::SQLite3 Boost::headers)
target_include_directories(server_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/study_server/src)

percept_add_test(server_http_test LABELS integration TIMEOUT 240
  SOURCES http_test.cpp
  LIBS percept_server Boost::headers Threads::Threads)
percept_add_test(server_api_test LABELS integration TIMEOUT 240
  SOURCES blinding_test.cpp report_fields_test.cpp recruitment_test.cpp forced_choice_http_test.cpp
  LIBS percept_server SQLite::SQLite3 Boost::headers Threads::Threads)
percept_add_test(server_durability_test LABELS integration TIMEOUT 240
  SOURCES durability_test.cpp
  LIBS percept_server SQLite::SQLite3 Boost::headers Threads::Threads)
add_subdirectory(postgres)
