# libFuzzer targets (PSPH_FUZZ=ON, clang). Every tests/fuzz/fuzz_<name>.cpp is one fuzzer, built
# into <build>/fuzz/, with its seed corpus in tests/fuzz/corpus/<name>/ and, if present, a
# dictionary tests/fuzz/<name>.dict. ctest runs each for PSPH_FUZZ_SECONDS; scripts/fuzz longer.
set(PSPH_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzzer runs as a ctest entry")
# Run by scripts/fuzz only: raw bytes reach the HDF5 library's own parser, where HDF5 1.10.8
# (Debian 12) has memory errors of its own that psph cannot fix (docs/reliability.md).
set(PSPH_FUZZ_NOT_IN_CTEST fuzz_ic_hdf5_bytes)

file(GLOB PSPH_FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${PSPH_FUZZERS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE psph_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  if(name IN_LIST PSPH_FUZZ_NOT_IN_CTEST)
    continue()
  endif()
  add_test(NAME ${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}>
                   ${PSPH_FUZZ_SECONDS} ${PROJECT_BINARY_DIR}/fuzz/${name}.work)
  # The budget plus start-up, corpus loading and the final merge of new inputs.
  math(EXPR timeout "${PSPH_FUZZ_SECONDS} + 120")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} ENVIRONMENT "OMP_NUM_THREADS=1")
endforeach()
