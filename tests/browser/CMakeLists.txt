# Browser tests (label browser): Debian chromium driven by playwright-core (npm ci), against a
# server on an ephemeral loopback port with a synthetic study.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE AND EXISTS /usr/bin/chromium)
  foreach(case column_ranking row_ranking touch)
    add_test(NAME browser.${case}
             COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${case}.test.mjs)
    set_tests_properties(browser.${case} PROPERTIES
      LABELS browser TIMEOUT 180
      ENVIRONMENT "PERCEPT_EXECUTABLE=$<TARGET_FILE:percept>;PERCEPT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
else()
  message(STATUS "browser tests skipped: node or /usr/bin/chromium missing")
endif()

# The analysis report as a reader sees it (analysis/, docs/analysis.md).
if(NODE_EXECUTABLE AND EXISTS /usr/bin/chromium)
  add_test(NAME browser.report COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report.test.mjs)
  set_tests_properties(browser.report PROPERTIES
    LABELS browser TIMEOUT 120
    ENVIRONMENT "PERCEPT_EXECUTABLE=$<TARGET_FILE:percept>;PERCEPT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
