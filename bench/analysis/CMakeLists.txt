# Benchmarks of the analysis part.
