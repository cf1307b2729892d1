#include "psph/timestep/timeline.hpp"

#include <bit>

#include <fmt/format.h>

namespace psph {

double Timeline::time(Tick ti) const {
  if (ti >= ticks) return t_end_;
  return t_begin_ + (t_end_ - t_begin_) * (static_cast<double>(ti) / static_cast<double>(ticks));
}

int Timeline::bin_for(double dt) const {
  if (!(dt >= tick())) return -1;
  const double steps = dt / tick();  // >= 1
  if (steps >= static_cast<double>(ticks)) return max_bin;
  // floor(log2(steps)) from the integer part, exact where the double is (steps < 2^53).
  const auto whole = static_cast<std::uint64_t>(steps);
  return std::bit_width(whole) - 1;
}

RunError Timeline::below_resolution(double dt, const std::string& who) const {
  return RunError(fmt::format(
      "timestep {:.6g} of {} is below the timeline resolution (2^-{} of the output interval "
      "[{:.9g}, {:.9g}])",
      dt, who, max_bin, t_begin_, t_end_));
}

int Timeline::synchronised_bin(Tick ti) {
  if (ti == 0) return max_bin;
  const int zeros = std::countr_zero(static_cast<std::uint64_t>(ti));
  return zeros < max_bin ? zeros : max_bin;
}

}  // namespace psph
