# libFuzzer harnesses, one per untrusted input: LAMMPS dumps (plain and
# gzip), the --config INI file, the --drum description file, and the HDF5
# readers' metadata checks. Built with clang in the sanitizer build
# (scripts/sanitize.sh); scripts/fuzz.sh runs them on the seed corpus of
# fuzz/corpus/<name>/.
function(drumseg_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;DEFINITIONS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE drumseg::analysis drumseg::sim ZLIB::ZLIB drumseg_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${F_DEFINITIONS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

drumseg_add_fuzzer(fuzz_dump SOURCES dump_fuzz.cpp)
drumseg_add_fuzzer(fuzz_dump_gzip SOURCES dump_fuzz.cpp DEFINITIONS DRUMSEG_FUZZ_GZIP)
drumseg_add_fuzzer(fuzz_config SOURCES config_fuzz.cpp ${PROJECT_SOURCE_DIR}/app/cli.cpp)
drumseg_add_fuzzer(fuzz_drum SOURCES drum_fuzz.cpp)
drumseg_add_fuzzer(fuzz_hdf5 SOURCES hdf5_fuzz.cpp)
