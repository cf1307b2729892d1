cmake_minimum_required(VERSION 3.25)
project(psph VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: users run physics, not debuggers.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PSPH_NATIVE "Compile with -march=native (binaries then only run on this CPU type)" OFF)
option(PSPH_BUILD_TESTS "Build the GoogleTest unit tests" ON)
option(PSPH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PSPH_FUZZ "Build the libFuzzer targets of tests/fuzz and their ctest entries (clang)" OFF)
set(PSPH_SANITIZE "" CACHE STRING
    "Sanitizers for every target, e.g. address;undefined (PSPH_FUZZ implies address;undefined)")

add_compile_options(-Wall -Wextra)
# psph never traps on floating-point exceptions and never reads errno after sqrt: this lets GCC
# compute both sides of a select and keep sqrt inline, so that the neighbour loops (masked lanes)
# vectorise. Values are unchanged (no reassociation or approximation, unlike -ffast-math).
add_compile_options(-fno-trapping-math -fno-math-errno)
if(PSPH_NATIVE)
  add_compile_options(-march=native)
endif()
if(PSPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PSPH_FUZZ needs clang's libFuzzer: configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT PSPH_SANITIZE)
    set(PSPH_SANITIZE address undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback from all of psph_core
endif()
if(PSPH_SANITIZE)
  # Stop at the first report (UBSan would otherwise print and go on); -g1 for file:line in traces.
  list(JOIN PSPH_SANITIZE "," psph_sanitizers)
  add_compile_options(-fsanitize=${psph_sanitizers} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${psph_sanitizers})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # The instrumentation keeps clang from vectorising the neighbour loops' `omp simd` loops,
    # which it reports at every instantiation (259 warnings a build); the Release build is the
    # one whose vectorisation counts.
    add_compile_options(-Wno-pass-failed)
  endif()
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "psph needs a parallel (MPI) HDF5: install libhdf5-openmpi-dev")
endif()
find_package(GSL REQUIRED)
# FFTW 3 and its MPI interface (power spectra, src/analysis/); no CMake package file ships with
# Debian's libfftw3-dev, so the libraries are found by name.
find_path(FFTW3_MPI_INCLUDE_DIR fftw3-mpi.h REQUIRED)
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
find_library(FFTW3_MPI_LIBRARY fftw3_mpi REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(src)
if(PSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PSPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PSPH_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
