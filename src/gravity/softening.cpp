#include "psph/gravity/softening.hpp"

#include <stdexcept>
#include <string>

#include "psph/gravity/softened_pair.hpp"

namespace psph::gravity {

std::vector<double> spline_supports(std::span<const std::uint8_t> types,
                                    const SofteningTable& eps) {
  std::vector<double> h(types.size());
  for (std::size_t i = 0; i < types.size(); ++i) {
    const int t = types[i];
    if (t >= num_particle_types || !(eps[t] > 0.0))
      throw std::invalid_argument("spline_supports: particle " + std::to_string(i) + " has type " +
                                  std::to_string(t) + " without a positive softening length");
    h[i] = spline_support_per_plummer_eps * eps[t];
  }
  return h;
}

}  // namespace psph::gravity
