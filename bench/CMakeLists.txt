# Benchmarks (Google Benchmark) and side-by-side comparisons with the reference tools.
# Speed goals live here, never in timed tests. Each part's benchmarks are in bench/<part>/.
add_subdirectory(analysis)
add_subdirectory(metrics)
add_subdirectory(render)
add_subdirectory(server)
add_subdirectory(startup)
add_subdirectory(study)
