# Benchmarks (plain timing drivers and Google Benchmark). Never run by ctest.
add_executable(drum_bench drum_bench.cpp)
target_link_libraries(drum_bench PRIVATE drumseg::sim drumseg_options)
