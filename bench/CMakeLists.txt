# Benchmarks (plain timing drivers and Google Benchmark). Never run by ctest.
add_executable(drum_bench drum_bench.cpp)
target_link_libraries(drum_bench PRIVATE drumseg::sim drumseg_options)
# Analysis throughput (grain-frames/s) on synthetic HDF5 and gzip dumps.
add_executable(analysis_throughput analysis_throughput.cpp)
target_include_directories(analysis_throughput PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(analysis_throughput PRIVATE drumseg::schema drumseg::sim ZLIB::ZLIB drumseg_options)
# Statistical agreement of two versions of sim/, or of two time steps (drum-2400 runs).
add_executable(drum_agreement drum_agreement.cpp)
target_link_libraries(drum_agreement PRIVATE drumseg::schema drumseg::sim drumseg_options)
# What a barrier and a cache line between the two cores cost on this host.
add_executable(core_link core_link.cpp)
target_include_directories(core_link PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(core_link PRIVATE OpenMP::OpenMP_CXX drumseg_options drumseg::theory)
# How many steps a binary contact needs: restitution and contact time of head-on impacts against K steps a contact.
add_executable(time_step_scan time_step_scan.cpp)
target_include_directories(time_step_scan PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(time_step_scan PRIVATE drumseg::sim drumseg_options)
