# Every tests/unit/test_<name>.cpp is one GoogleTest executable, registered with ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB PSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src ${PSPH_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE psph_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
endforeach()

# Command-line tests (bad parameter files, bad ICs, snapshots): scripts in tests/cli driven by ctest.
file(GLOB PSPH_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(script ${PSPH_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:psph> ${PROJECT_SOURCE_DIR})
endforeach()
