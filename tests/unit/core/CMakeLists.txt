percept_add_test(core_unit_tests LABELS unit
  SOURCES config_test.cpp json_output_test.cpp progress_test.cpp sha256_test.cpp
  LIBS percept_core)
