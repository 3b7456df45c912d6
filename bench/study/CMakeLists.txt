# Calibration of the study pipeline with simulated observers (validation only):
# build/release/bench/study/null_calibration [--panels 1000] [--observers 50] [--work DIR]
if(NOT TARGET percept_simulation)  # tests not built: the observer library alone
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/simulation ${CMAKE_BINARY_DIR}/simulation)
endif()
add_executable(null_calibration null_calibration.cpp)
target_link_libraries(null_calibration PRIVATE percept_simulation percept_warnings)
