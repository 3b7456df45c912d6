# Benchmarks (Google Benchmark) and side-by-side comparisons with the reference tools.
# Speed goals live here, never in timed tests. Run: cmake --build --preset release --target bench
add_custom_target(bench COMMENT "Benchmarks: see bench/README.md")
