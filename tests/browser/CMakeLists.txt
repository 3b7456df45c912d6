# Browser tests (label browser): Debian chromium driven by playwright-core (npm ci), each a node
# script <case>.test.mjs against a real `percept serve` on an ephemeral loopback port.
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE OR NOT EXISTS /usr/bin/chromium)
  message(STATUS "browser tests skipped: node or /usr/bin/chromium missing")
  return()
endif()

function(percept_add_browser_test case timeout labels)
  add_test(NAME browser.${case} COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${case}.test.mjs)
  set_tests_properties(browser.${case} PROPERTIES
    LABELS "${labels}" TIMEOUT ${timeout}
    ENVIRONMENT "PERCEPT_EXECUTABLE=$<TARGET_FILE:percept>;PERCEPT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# The participant pages on a synthetic study: the flows, synced playback, and what a participant
# sees at 1366×768, 1920×1080 and on a phone (size, direction, blinding, slow networks, axe-core),
# and the pages that end a visit early (decline, study full, refused phone: codes, redirects), and
# an answer the server refuses (the notice, and the task brought back).
foreach(case column_ranking row_ranking touch sync presentation_rows presentation_columns forced_choice
        recruitment refused_answer)
  percept_add_browser_test(${case} 180 browser)
endforeach()
# The analysis report as a reader sees it (analysis/, docs/analysis.md).
percept_add_browser_test(report 120 browser)
# The whole path (issue #9): study build --preview, serve, two participants, export, analyze.
percept_add_browser_test(whole_path 600 "browser;gl")
