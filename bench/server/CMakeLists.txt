# Benchmarks of the server part.
