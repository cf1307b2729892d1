#include "psph/ranks/mpi_io_components.hpp"

#include <cstdlib>

namespace psph {

void choose_mpi_io_components() {
  if (std::getenv(mpi_io_component_variable) || std::getenv(shared_file_pointer_variable)) return;
  setenv(mpi_io_component_variable, "^ompio", 0);
}

}  // namespace psph
