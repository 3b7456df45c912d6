# Test layout: unit/ (no context, no process), gl/ (needs an OpenGL context: label gl),
# integration/ (runs the percept executable or a server), browser/ (chromium via playwright-core).
# fixtures/ holds committed reference values and the scripts that made them.
add_library(percept_test_support STATIC support/process.cpp)
target_include_directories(percept_test_support PUBLIC support)
target_compile_definitions(percept_test_support PUBLIC
  PERCEPT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PERCEPT_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  PERCEPT_EXECUTABLE="$<TARGET_FILE:percept>")
target_link_libraries(percept_test_support PUBLIC GTest::gtest PRIVATE percept_warnings)
add_dependencies(percept_test_support percept)

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(gl)
add_subdirectory(browser)
add_subdirectory(temporal)
add_subdirectory(simulation)
