# Unit tests of the analysis part (percept_add_test ... LABELS unit).
percept_add_test(analysis_ranking_test LABELS unit SOURCES ranking_test.cpp LIBS percept_analysis)
percept_add_test(analysis_reference_test LABELS unit SOURCES reference_test.cpp
                 LIBS percept_analysis nlohmann_json::nlohmann_json)
percept_add_test(analysis_scaling_test LABELS unit SOURCES scaling_test.cpp LIBS percept_analysis)
percept_add_test(analysis_stats_cli_test LABELS integration SOURCES stats_cli_test.cpp
                 LIBS nlohmann_json::nlohmann_json)
add_dependencies(analysis_stats_cli_test percept)
percept_add_test(analysis_stability_test LABELS unit SOURCES stability_test.cpp LIBS percept_analysis)
percept_add_test(analysis_analyze_cli_test LABELS integration SOURCES analyze_cli_test.cpp
                 LIBS percept_analysis nlohmann_json::nlohmann_json)
add_dependencies(analysis_analyze_cli_test percept)
percept_add_test(analysis_options_reference_test LABELS unit SOURCES options_reference_test.cpp
                 LIBS percept_analysis nlohmann_json::nlohmann_json)
percept_add_test(analysis_magnitude_test LABELS unit SOURCES magnitude_test.cpp
                 LIBS percept_analysis)
percept_add_test(analysis_plackett_luce_test LABELS unit SOURCES plackett_luce_test.cpp
                 LIBS percept_analysis nlohmann_json::nlohmann_json)
percept_add_test(analysis_bootstrap_test LABELS unit SOURCES bootstrap_test.cpp
                 LIBS percept_analysis)
percept_add_test(analysis_plan_test LABELS unit SOURCES plan_test.cpp
                 LIBS percept_analysis Boost::headers)
percept_add_test(analysis_dashboard_agreement_test LABELS unit
                 SOURCES dashboard_agreement_test.cpp
                 LIBS percept_analysis percept_server nlohmann_json::nlohmann_json)
target_include_directories(analysis_dashboard_agreement_test PRIVATE
                           ${PROJECT_SOURCE_DIR}/study_server/src)
percept_add_test(analysis_chapter11_report_test LABELS integration
                 SOURCES chapter11_report_test.cpp
                 LIBS percept_analysis nlohmann_json::nlohmann_json)
add_dependencies(analysis_chapter11_report_test percept)
# The forced-choice analysis hook (binomial test vs scipy, counts, Case V, results.json and
# report.html of a study of forced choices only), from the kind's file.
percept_add_test(analysis_forced_choice_test LABELS unit SOURCES forced_choice_test.cpp
                 LIBS percept_analysis percept_task_kinds nlohmann_json::nlohmann_json)
# The results schema: analyze's outputs byte-identical to the goldens, and the report and tables
# rendered from results read back from results.json (tests/fixtures/analysis/results).
percept_add_test(analysis_results_golden_test LABELS integration SOURCES results_golden_test.cpp)
add_dependencies(analysis_results_golden_test percept)
percept_add_test(analysis_results_report_test LABELS unit SOURCES results_report_test.cpp
                 LIBS percept_analysis percept_task_kinds nlohmann_json::nlohmann_json)
# The responses export as `percept analyze` reads it (formats/responses.hpp): errors name the
# JSON path.
percept_add_test(analysis_responses_test LABELS integration SOURCES responses_test.cpp
                 LIBS percept_analysis nlohmann_json::nlohmann_json)
add_dependencies(analysis_responses_test percept)
percept_add_test(analysis_forced_choice_cli_test LABELS integration
                 SOURCES forced_choice_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(analysis_forced_choice_cli_test percept)
