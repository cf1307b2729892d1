#pragma once
// How the timestep code sees the ghost particles of the domain layer (domain/halo.hpp): indices
// [owned, p.size()) are copies of other ranks' particles, carrying their owners' step state.
// Per-particle values computed by the owners (the bins and signal velocities the limiter
// compares) reach the ghosts through share_values(). The default is a single rank: every particle owned, nothing to share.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace psph {

struct GhostSteps {
  std::size_t owned = std::numeric_limits<std::size_t>::max();
  // Copies the owned values of a per-particle vector to the ghosts (collective).
  std::function<void(std::vector<int>&)> share;
  std::function<void(std::vector<double>&)> share_real;
  // The ghosts whose step ends now (filled by the stepper).
  std::vector<std::uint32_t> active;

  std::size_t owned_of(std::size_t n) const { return std::min(owned, n); }
  void share_values(std::vector<int>& values) const {
    if (share) share(values);
  }
  void share_values(std::vector<double>& values) const {
    if (share_real) share_real(values);
  }
};

}  // namespace psph
