# The single `percept` executable: parses the verb and dispatches to the parts.
add_executable(percept main.cpp project_commands.cpp)
target_link_libraries(percept PRIVATE
  percept_core percept_render percept_metrics percept_analysis percept_server percept_study percept_warnings)
