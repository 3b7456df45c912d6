percept_add_test(formats_unit_tests LABELS unit
  SOURCES csv_test.cpp manifest_test.cpp results_test.cpp responses_test.cpp svg_test.cpp
  LIBS percept_formats)
