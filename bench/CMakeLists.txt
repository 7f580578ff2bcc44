# Benchmarks (Google Benchmark and plain timing drivers). Never run by ctest.
