# Benchmarks of the metrics part: Google Benchmark timings (metrics_bench), the side-by-side
# comparison with scikit-image (compare_skimage.py runs both) and the ACE parameter study.
add_executable(metrics_bench metrics_bench.cpp)
target_link_libraries(metrics_bench PRIVATE percept_metrics benchmark::benchmark percept_warnings)
add_executable(metrics_ace_sweep ace_sweep.cpp)
target_link_libraries(metrics_ace_sweep PRIVATE percept_metrics percept_warnings)
