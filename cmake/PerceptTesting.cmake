include(GoogleTest)

# percept_add_test(NAME LABELS <labels...> SOURCES <files...> [LIBS <targets...>])
# One GoogleTest executable whose tests CTest discovers and labels
# (unit, gl, integration, browser, slow).
function(percept_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} percept_test_support GTest::gtest_main
                        percept_warnings)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()
