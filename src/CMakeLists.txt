# psph_core: everything but main(). Each module directory lists its own sources.
add_library(psph_core STATIC)
target_include_directories(psph_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(psph_core PUBLIC MPI::MPI_CXX OpenMP::OpenMP_CXX
                      ${HDF5_C_LIBRARIES} GSL::gsl fmt::fmt ${FFTW3_MPI_LIBRARY} ${FFTW3_LIBRARY})
target_include_directories(psph_core SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(psph_core PUBLIC PSPH_VERSION="${PROJECT_VERSION}")

file(GLOB_RECURSE PSPH_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ranks/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/params/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/tree/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/domain/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/hydro/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/timestep/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gravity/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/turbulence/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
list(FILTER PSPH_CORE_SOURCES EXCLUDE REGEX ".*/app/main\\.cpp$")
target_sources(psph_core PRIVATE ${PSPH_CORE_SOURCES})
# The standard and fmt headers most sources include, parsed once instead of in every source:
# parsing them was about a fifth of a source's compile time, paid twice by scripts/test (the
# Release and the sanitizer build; docs/architecture.md, "Build").
target_precompile_headers(psph_core PRIVATE <algorithm> <array> <cmath> <cstdint> <limits>
                          <numeric> <span> <stdexcept> <string> <vector> <fmt/format.h>)

add_executable(psph app/main.cpp)
target_link_libraries(psph PRIVATE psph_core CLI11::CLI11)
set_target_properties(psph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
