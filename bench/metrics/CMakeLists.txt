# Benchmarks of the metrics part.
