#pragma once
// The work done by the driving acceleration in the kicks of a phase. A kick changes a particle's
// velocity by v_a - v_b = acc tau (acc = hydro + driving, tau the kick's length, possibly a sum of
// kicks with the same acc, as a wake-up's correction), and its kinetic energy by exactly
//   m acc . (v_a + v_b) / 2 tau,
// of which m drive_acc . (v_a + v_b) / 2 tau is the driving's (acc is linear in its parts).
// tau = (v_a - v_b) . acc / |acc|^2 is recovered from the velocities, so the kicks themselves
// need not report it.
#include <cstddef>
#include <vector>

#include "psph/core/particles.hpp"

namespace psph {

class DrivingWork {
 public:
  // Remembers the velocities of the particles [0, owned).
  void before(const Particles& p, std::size_t owned);
  // The driving work of the kicks since before() on this rank's particles.
  double after(const Particles& p) const;

 private:
  Vec3Field vel_;
};

}  // namespace psph
