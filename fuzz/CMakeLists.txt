# Fuzz harnesses, one per untrusted input: LAMMPS dumps (plain and gzip), the
# --config INI file, the --drum description file, and the HDF5 readers
# (their metadata checks, and damaged bytes). Each harness is built twice:
#  - replay_<name> (every build): runs the harness once on each file of its
#    seed corpus fuzz/corpus/<name>/, as the CTest test fuzz_replay_<name>,
#    so that an input that once crashed stays a regression test;
#  - fuzz_<name> (DRUMSEG_BUILD_FUZZ, clang): the libFuzzer executable that
#    scripts/fuzz.sh runs from that corpus.
# The HDF5 harness uses LLVM's header-only FuzzedDataProvider.h: with
# another compiler than clang it is copied from clang's resource directory
# (without that directory's other, compiler-specific headers).
set(drumseg_fuzz_include "")
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(GLOB drumseg_fdp /usr/lib/llvm-*/lib/clang/*/include/fuzzer/FuzzedDataProvider.h)
  if(drumseg_fdp)
    list(GET drumseg_fdp 0 drumseg_fdp)
    file(COPY ${drumseg_fdp} DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/include/fuzzer)
    set(drumseg_fuzz_include ${CMAKE_CURRENT_BINARY_DIR}/include)
  else()
    message(STATUS "fuzz: no FuzzedDataProvider.h (Debian clang); replay_hdf5 not built")
    set(drumseg_no_fdp ON)
  endif()
endif()

function(drumseg_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;DEFINITIONS" ${ARGN})
  if(name MATCHES "^hdf5" AND drumseg_no_fdp)
    return()
  endif()
  set(kinds replay)
  if(DRUMSEG_BUILD_FUZZ)
    list(APPEND kinds fuzz)
  endif()
  foreach(kind IN LISTS kinds)
    set(target ${kind}_${name})
    add_executable(${target} ${F_SOURCES})
    target_link_libraries(${target} PRIVATE drumseg::schema drumseg::sim ZLIB::ZLIB drumseg_options)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${drumseg_fuzz_include})
    target_compile_definitions(${target} PRIVATE ${F_DEFINITIONS})
  endforeach()
  target_sources(replay_${name} PRIVATE replay_main.cpp)
  add_test(NAME fuzz_replay_${name} COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  # Scratch files go to TMPDIR (std::filesystem::temp_directory_path).
  set(environment "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")
  if(name STREQUAL "hdf5_bytes")
    # libhdf5 (1.10) leaks on its error paths for damaged files
    # (HDFGroup/hdf5#3790, #6677); scripts/fuzz.sh runs it the same way.
    list(APPEND environment "ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1:check_initialization_order=1")
  endif()
  set_tests_properties(fuzz_replay_${name} PROPERTIES ENVIRONMENT "${environment}")
  if(DRUMSEG_BUILD_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

drumseg_add_fuzzer(dump SOURCES dump_fuzz.cpp)
drumseg_add_fuzzer(dump_gzip SOURCES dump_fuzz.cpp DEFINITIONS DRUMSEG_FUZZ_GZIP)
drumseg_add_fuzzer(config SOURCES config_fuzz.cpp ${PROJECT_SOURCE_DIR}/app/cli.cpp)
drumseg_add_fuzzer(drum SOURCES drum_fuzz.cpp)
drumseg_add_fuzzer(hdf5 SOURCES hdf5_fuzz.cpp)
drumseg_add_fuzzer(hdf5_bytes SOURCES hdf5_fuzz.cpp DEFINITIONS DRUMSEG_FUZZ_BYTES)
