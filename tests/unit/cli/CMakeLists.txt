# The verb table of the thin `percept` against the parts' own registration.
percept_add_test(cli_verb_table_test LABELS unit
  SOURCES verb_table_test.cpp ${PROJECT_SOURCE_DIR}/cli/verb_table.cpp
  LIBS percept_render percept_metrics percept_metrics_temporal percept_analysis percept_server
       percept_study)
target_include_directories(cli_verb_table_test PRIVATE ${PROJECT_SOURCE_DIR}/cli)
