#include "psph/app/openmp_wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace psph {

void choose_openmp_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  execv("/proc/self/exe", argv);  // returns only on failure: run on with libgomp's default
  unsetenv("OMP_WAIT_POLICY");
}

}  // namespace psph
