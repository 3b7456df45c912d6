percept_add_test(cli_contract_tests LABELS integration
  SOURCES cli_contract_test.cpp
  LIBS nlohmann_json::nlohmann_json)
