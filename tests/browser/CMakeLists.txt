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

# The whole path (issue #9): study build --preview, serve, two participants, export, analyze.
if(NODE_EXECUTABLE AND EXISTS /usr/bin/chromium)
  add_test(NAME browser.whole_path
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/whole_path.test.mjs)
  set_tests_properties(browser.whole_path PROPERTIES
    LABELS "browser;gl" TIMEOUT 600
    ENVIRONMENT "PERCEPT_EXECUTABLE=$<TARGET_FILE:percept>;PERCEPT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
