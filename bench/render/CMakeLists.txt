# Benchmarks of the render part.
