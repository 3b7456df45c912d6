# Benchmarks of the render part.
# Fractalization study stimuli (issue #7): gallery classes, fractalization, both sets end to end.
add_executable(fractalize_bench fractalize_bench.cpp)
target_link_libraries(fractalize_bench PRIVATE percept_render benchmark::benchmark percept_warnings)
