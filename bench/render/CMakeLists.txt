# Benchmarks of the render part.
# Fractalization study stimuli (issue #7): gallery classes, fractalization, both sets end to end.
add_executable(fractalize_bench fractalize_bench.cpp)
target_link_libraries(fractalize_bench PRIVATE percept_render benchmark::benchmark percept_warnings)
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE percept_render benchmark::benchmark percept_warnings)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
target_compile_definitions(render_bench PRIVATE PERCEPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(methods_bench methods_bench.cpp)
target_link_libraries(methods_bench PRIVATE percept_render benchmark::benchmark nlohmann_json::nlohmann_json
  percept_warnings)
target_compile_definitions(methods_bench PRIVATE PERCEPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(methods_npr_gabor_sweep methods_npr_gabor_sweep.cpp)
target_link_libraries(methods_npr_gabor_sweep PRIVATE percept_render percept_warnings)
target_include_directories(methods_npr_gabor_sweep PRIVATE ${PROJECT_SOURCE_DIR}/renderer
  ${PROJECT_SOURCE_DIR}/renderer/include)
target_compile_definitions(methods_npr_gabor_sweep PRIVATE PERCEPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
