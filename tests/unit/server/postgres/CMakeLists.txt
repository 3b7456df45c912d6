# The PostgreSQL store and the multi-front-end deployment, against a real PostgreSQL server
# (a throw-away cluster per test binary, postgres_cluster.hpp) and a real haproxy: label
# integration, names server_postgres_* (ctest -R server_postgres). Skipped (GTest skip naming
# the package) only where the server binaries are absent; CI installs them
# (scripts/debian-packages.txt, group test).
#
# One CTest test per binary, not per case (percept_add_test discovers every case and runs each
# in its own process): the cases of a binary share one cluster and one study, which is most of
# their cost (initdb, ffmpeg).
function(percept_postgres_test name timeout)
  add_executable(${name} ${ARGN})
  # The store's classes linked in (postgres_store_test); open_store still loads the module
  # (the conformance suite), which takes its percept symbols from the test binary.
  target_link_libraries(${name} PRIVATE percept_store_postgresql_linked Boost::headers
                        Threads::Threads percept_test_support GTest::gtest_main percept_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  set_target_properties(${name} PROPERTIES ENABLE_EXPORTS ON)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT ${timeout}
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

percept_postgres_test(server_postgres_store_test 180
  postgres_store_test.cpp store_conformance_postgres_test.cpp)
# `percept serve --db postgresql://…` processes killed with SIGKILL under load: one front end
# (durability), then two behind haproxy.
percept_postgres_test(server_postgres_process_test 240
  postgres_durability_test.cpp postgres_haproxy_test.cpp)
