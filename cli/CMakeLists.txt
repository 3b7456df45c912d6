# `percept` parses the global flags and the verb and execs the part's executable that runs it
# (verb_table.cpp; docs/architecture.md, "How verbs are loaded"). It links no part, so
# --version and --help load nothing but the C++ runtime; each part executable links only its
# part. All of them sit in this folder of the build tree (tests run build/release/cli/percept)
# and in <prefix>/libexec/percept when installed.
add_executable(percept main.cpp verb_table.cpp)
target_link_libraries(percept PRIVATE percept_core percept_warnings)
# percept_core's libcrypto serves only sha256.cpp, which `percept` does not link in.
target_link_options(percept PRIVATE -Wl,--as-needed)

set(percept_parts
  "render:percept_render"
  "metrics:percept_metrics"
  "metrics_temporal:percept_metrics_temporal"
  "analysis:percept_analysis"
  "server:percept_server"
  "study:percept_study")
set(percept_part_programs)
foreach(entry ${percept_parts})
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 part)
  list(GET entry 1 library)
  string(REPLACE "_" "-" program percept-${part})
  add_executable(${program} parts/${part}_main.cpp)
  target_link_libraries(${program} PRIVATE ${library} percept_warnings)
  target_link_options(${program} PRIVATE -Wl,--as-needed)
  add_dependencies(percept ${program})  # building `percept` builds every verb
  list(APPEND percept_part_programs ${program})
endforeach()
# The PostgreSQL store module (percept-store-postgresql.so) takes its percept symbols from here.
set_target_properties(percept-server PROPERTIES ENABLE_EXPORTS ON)
# `percept analyze` runs the task kinds' analysis hooks (percept/analysis/kind_analysis.hpp),
# which live with the kinds: percept-analysis links them (no database or HTTP library).
target_link_libraries(percept-analysis PRIVATE percept_task_kinds)

# `cmake --install build/release [--prefix DIR]`: the binary, its part executables and modules
# (libexec/percept), the participant pages and dashboard (found by `percept serve` in
# <prefix>/share/percept/web) and the docs.
install(TARGETS percept RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${percept_part_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/percept)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/percept/web)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
