# drumseg — DEM of a vertically vibrating drum, checked against the closed-form
# theory of Li et al. (filling-fraction-driven segregation). One library per
# folder; the `drumseg` executable in app/ is a thin layer over them.
cmake_minimum_required(VERSION 3.20)
project(drumseg VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Off by default: a binary built on one machine must run on any x86-64 (the
# contact loops pick an AVX2 copy at run time, sim/contact_batch.cpp).
option(DRUMSEG_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)
option(DRUMSEG_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DRUMSEG_BUILD_BENCH "Build the benchmarks" ON)
option(DRUMSEG_BUILD_PYTHON "Build the Python module drumseg (pybind11; python/CMakeLists.txt)" ON)
# The Python module links the static libraries into a shared object: they
# must be position independent. Without semantic interposition, -fPIC code
# still inlines and calls its own functions directly, as the executables do.
if(DRUMSEG_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
# The sanitizer build of scripts/sanitize.sh: every target with AddressSanitizer
# and UndefinedBehaviorSanitizer, float-cast-overflow named as well (GCC's
# "undefined" leaves it out), stopping at the first report.
option(DRUMSEG_SANITIZE "Build everything with ASan + UBSan (+ float-cast-overflow)" OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND DRUMSEG_SANITIZE)
  set(drumseg_fuzz_default ON)
else()
  set(drumseg_fuzz_default OFF)
endif()
option(DRUMSEG_BUILD_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; default with DRUMSEG_SANITIZE)"
       ${drumseg_fuzz_default})
if(DRUMSEG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  # Clang's UBSan checks (object-size, alignment, null) make Eigen's small
  # functions too big for its inliner: a DEM step is then mostly calls to
  # one-line coefficient accessors (twice the time, by perf). Forced
  # inlining keeps every check, in the caller. (Measured with clang only.)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_definitions("EIGEN_STRONG_INLINE=inline __attribute__((always_inline))")
  endif()
endif()
if(DRUMSEG_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DRUMSEG_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback for the fuzzers in all code they reach.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options iostreams)
# 1.10.2: H5F_LIBVER_V18, the checksummed format runs are written in.
find_package(HDF5 1.10.2 REQUIRED COMPONENTS C CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)
# ISA-L's igzip inflates gzip dumps 2-3x faster than zlib (io/line_reader).
find_path(ISAL_INCLUDE_DIR isa-l/igzip_lib.h REQUIRED)
find_library(ISAL_LIBRARY isal REQUIRED)
add_library(isal INTERFACE IMPORTED)
target_include_directories(isal INTERFACE ${ISAL_INCLUDE_DIR})
target_link_libraries(isal INTERFACE ${ISAL_LIBRARY})
find_package(nlohmann_json 3 REQUIRED)

# Warnings and optimisation flags, applied PRIVATE to every target of ours.
add_library(drumseg_options INTERFACE)
target_compile_options(drumseg_options INTERFACE -Wall -Wextra -Wpedantic)
# drumseg_version.h: the version above, the one every file and report names.
configure_file(cmake/drumseg_version.h.in ${PROJECT_BINARY_DIR}/generated/drumseg_version.h @ONLY)
target_include_directories(drumseg_options INTERFACE ${PROJECT_BINARY_DIR}/generated)
if(DRUMSEG_BUILD_PYTHON)
  target_compile_options(drumseg_options INTERFACE -fno-semantic-interposition)
endif()
if(DRUMSEG_NATIVE)
  target_compile_options(drumseg_options INTERFACE $<$<CONFIG:Release,RelWithDebInfo>:-march=native>)
endif()

# HDF5's C++ API as one imported target.
add_library(drumseg_hdf5 INTERFACE)
target_include_directories(drumseg_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(drumseg_hdf5 INTERFACE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_compile_definitions(drumseg_hdf5 INTERFACE ${HDF5_DEFINITIONS})

add_subdirectory(theory)
add_subdirectory(sim)
add_subdirectory(options)
add_subdirectory(io)
add_subdirectory(analysis)
add_subdirectory(schema)


add_subdirectory(plots)
add_subdirectory(report)
add_subdirectory(app)
if(DRUMSEG_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(DRUMSEG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(DRUMSEG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DRUMSEG_BUILD_FUZZ AND NOT DRUMSEG_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
