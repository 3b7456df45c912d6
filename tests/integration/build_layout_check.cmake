# Two promises of the build (docs/architecture.md, "Installing" in README.md), checked with the
# real tools: `cmake --install` lays out a working percept (binary, its part executables and
# modules in libexec/percept, web pages, docs), and a build
# with the tests and benchmarks off configures with GoogleTest and Google Benchmark hidden, and a
# test with two labels (percept_add_test) carries both.
# cmake -DBUILD_DIR=… -DSOURCE_DIR=… -DWORK_DIR=… -P build_layout_check.cmake
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
foreach(file bin/percept share/percept/web/index.html share/percept/web/app.js
             share/doc/percept/formats.md share/doc/percept/README.md
             libexec/percept/percept-render libexec/percept/percept-metrics
             libexec/percept/percept-metrics-temporal libexec/percept/percept-analysis
             libexec/percept/percept-server libexec/percept/percept-study
             libexec/percept/percept-metrics-dft.so libexec/percept/percept-metrics-oiio.so
             libexec/percept/percept-store-postgresql.so)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "cmake --install did not install ${file}")
  endif()
endforeach()
execute_process(COMMAND ${prefix}/bin/percept --version RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^percept ")
  message(FATAL_ERROR "the installed percept --version failed (${rc}): ${out}")
endif()
# A verb runs in its part's executable, found in libexec/percept (metric temporal: two hops).
file(WRITE ${WORK_DIR}/ranks.csv "A,B,C\n1,2,3\n1,3,2\n2,1,3\n")
foreach(args "stats;kendall-w;${WORK_DIR}/ranks.csv;--json" "metric;temporal;--help")
  execute_process(COMMAND ${prefix}/bin/percept ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "(\"W\"|--flow)")
    message(FATAL_ERROR "the installed percept ${args} failed (${rc}): ${out}${err}")
  endif()
endforeach()
# The PostgreSQL store module loads from libexec/percept and tries to connect (nothing on port 1).
execute_process(COMMAND ${prefix}/bin/percept export --db postgresql://percept@127.0.0.1:1/x
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "cannot connect to PostgreSQL")
  message(FATAL_ERROR "the installed percept export --db postgresql://… failed (${rc}): ${err}")
endif()

execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/no-tests -G Ninja
          -DPERCEPT_BUILD_TESTS=OFF -DPERCEPT_BUILD_BENCH=OFF
          -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "a build without tests needs GoogleTest or Google Benchmark:\n${err}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})

execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${BUILD_DIR} -N -L gl
                OUTPUT_VARIABLE listed RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT listed MATCHES "ExternalMethodExample")
  message(FATAL_ERROR "a test labelled 'integration gl' is missing from ctest -L gl:\n${listed}")
endif()
