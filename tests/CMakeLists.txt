# Every tests/unit/test_<name>.cpp is one GoogleTest executable, registered with ctest. MPI
# GoogleTest programs — tests/unit/test_parallel_<name>.cpp and tests/mpi/test_<name>.cpp — share
# main() (unit/mpi_test_main.cpp) and run under mpirun as scripts/lib.sh starts it.
find_package(GTest REQUIRED)
include(GoogleTest)

find_program(PSPH_MPIRUN NAMES mpirun mpiexec REQUIRED)
# Unbound and yielding while idle: ctest -j runs jobs side by side (scripts/psph_tools/mpirun.py).
set(PSPH_MPIRUN_FLAGS --oversubscribe --bind-to none --mca mpi_yield_when_idle 1)
execute_process(COMMAND id -u OUTPUT_VARIABLE psph_uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(psph_uid STREQUAL "0")
  list(APPEND PSPH_MPIRUN_FLAGS --allow-run-as-root)
endif()

# How every test program is compiled: psph_core, GoogleTest, the source directory.
function(psph_test_flags name)
  target_link_libraries(${name} PRIVATE psph_core GTest::gtest)
  target_compile_definitions(${name} PRIVATE PSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# GoogleTest and the standard headers most test programs include, precompiled once for all of
# them (as psph_core's, src/CMakeLists.txt): a program reuses them if it was compiled with the
# same flags, hence the one psph_test_flags for this target and every program.
add_library(psph_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/unit/precompiled_headers.cpp)
psph_test_flags(psph_test_pch)
target_precompile_headers(psph_test_pch PRIVATE <gtest/gtest.h> <algorithm> <array> <cmath>
                          <cstdint> <numeric> <random> <string> <vector> <fmt/format.h>)

function(psph_test_program name)
  psph_test_flags(${name})
  target_precompile_headers(${name} REUSE_FROM psph_test_pch)
endfunction()

# An MPI GoogleTest program from src, run as ctest entries <name>_np<N>, N each of the arguments.
function(psph_mpi_gtest src)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/unit/mpi_test_main.cpp)
  psph_test_program(${name})
  foreach(np ${ARGN})
    add_test(NAME ${name}_np${np}
             COMMAND ${PSPH_MPIRUN} ${PSPH_MPIRUN_FLAGS} -np ${np} $<TARGET_FILE:${name}>)
    set_tests_properties(${name}_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300
                         ENVIRONMENT "OMP_NUM_THREADS=1")
  endforeach()
endfunction()

file(GLOB PSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src ${PSPH_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_parallel_")
    psph_mpi_gtest(${src} 1 2 3 4)
  else()
    add_executable(${name} ${src})
    psph_test_program(${name})
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
    # Each case takes seconds (tens under ASan): 300 s fails a hang without stalling the run.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" TIMEOUT 300)
  endif()
endforeach()

# Command-line tests (bad parameter files, bad ICs, snapshots): scripts in tests/cli driven by ctest.
file(GLOB PSPH_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(script ${PSPH_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:psph> ${PROJECT_SOURCE_DIR})
  # Each script runs psph on small files, about a minute in all (several under ASan).
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 600)
endforeach()

# MPI tests (tests/mpi): the domain's GoogleTest programs, and the rank-agreement runs of the ci
# problems.
file(GLOB PSPH_MPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/test_*.cpp)
foreach(src ${PSPH_MPI_TESTS})
  psph_mpi_gtest(${src} 1 3 4)
endforeach()
set(PSPH_TEST_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python)
foreach(problem sod sedov)
  add_test(NAME mpi_${problem}_ranks_agree
           COMMAND ${PSPH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mpi/rank_agreement.py
                   $<TARGET_FILE:psph> ${PROJECT_SOURCE_DIR} ${problem} 2 3 4)
  set_tests_properties(mpi_${problem}_ranks_agree PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
endforeach()
# Adaptive Sod: some ranks have every particle active while others do not.
add_test(NAME mpi_sod_adaptive_ranks_agree
         COMMAND ${PSPH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mpi/rank_agreement.py
                 $<TARGET_FILE:psph> ${PROJECT_SOURCE_DIR} sod 2 --adaptive --time-max 0.2)
set_tests_properties(mpi_sod_adaptive_ranks_agree PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
# Two output intervals: the steps after a segment end read what every ghost got at it.
add_test(NAME mpi_sedov_adaptive_ranks_agree
         COMMAND ${PSPH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mpi/rank_agreement.py
                 $<TARGET_FILE:psph> ${PROJECT_SOURCE_DIR} sedov 2 4 --adaptive --segments 2)
add_test(NAME mpi_sedov_adaptive_4ranks
         COMMAND ${PSPH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mpi/sedov_adaptive.py
                 $<TARGET_FILE:psph> ${PROJECT_SOURCE_DIR} 4
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/mpi)
set_tests_properties(mpi_sedov_adaptive_ranks_agree mpi_sedov_adaptive_4ranks PROPERTIES
                     TIMEOUT 900 RUN_SERIAL TRUE)
add_test(NAME mpi_sedov_rebalance_ranks_agree
         COMMAND ${PSPH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mpi/rank_agreement.py
                 $<TARGET_FILE:psph> ${PROJECT_SOURCE_DIR} sedov 2 3 --adaptive --time-max 0.004
                 --set "InjectionCentre=1.5 1.5 1.5" --expect-rebalance)
set_tests_properties(mpi_sedov_rebalance_ranks_agree PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
