#include "psph/turbulence/driving_modes.hpp"

#include <cmath>

namespace psph {

namespace {
bool in_half_space(int x, int y, int z) { return x > 0 || (x == 0 && (y > 0 || (y == 0 && z > 0))); }
}  // namespace

std::vector<std::array<int, 3>> driven_modes(double n_min, double n_max) {
  std::vector<std::array<int, 3>> modes;
  const int reach = static_cast<int>(std::floor(n_max));
  for (int x = -reach; x <= reach; ++x)
    for (int y = -reach; y <= reach; ++y)
      for (int z = -reach; z <= reach; ++z) {
        const double n = std::sqrt(double(x * x + y * y + z * z));
        if (in_half_space(x, y, z) && n >= n_min && n <= n_max) modes.push_back({x, y, z});
      }
  return modes;
}

}  // namespace psph
