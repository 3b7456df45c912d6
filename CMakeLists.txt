cmake_minimum_required(VERSION 3.25)
project(percept VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Perceptual evaluation of temporally coherent stylization of 3D animations")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PERCEPT_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(PERCEPT_BUILD_TESTS "Build the test suite" ON)
option(PERCEPT_BUILD_BENCH "Build the benchmarks" ON)

# Warnings for our own targets only (third-party headers are included as SYSTEM).
add_library(percept_warnings INTERFACE)
target_compile_options(percept_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${PERCEPT_WERROR}>:-Werror>)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PerceptDependencies)
include(PerceptVersion)
include(PerceptTesting)
include(GNUInstallDirs)

enable_testing()

add_subdirectory(core)
add_subdirectory(formats)
add_subdirectory(renderer)
add_subdirectory(metrics)
add_subdirectory(analysis)
add_subdirectory(study_server)
add_subdirectory(study)
add_subdirectory(cli)
if(PERCEPT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PERCEPT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
