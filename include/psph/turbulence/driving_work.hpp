#pragma once
// The energy that crosses the gas's boundary in the kicks of a phase: the work of the driving
// acceleration and the heat an isothermal gas gives its heat bath. A kick changes a particle's
// velocity by v_a - v_b = acc tau (acc = hydro + driving, tau the kick's length, possibly a sum of
// kicks with the same acc, as a wake-up's correction), and its kinetic energy by exactly
//   m acc . (v_a + v_b) / 2 tau,
// of which m drive_acc . (v_a + v_b) / 2 tau is the driving's (acc is linear in its parts). The
// heat removed in the same kicks is m heat_removed tau (the rate is set with acc, by the same
// force evaluation). tau = (v_a - v_b) . acc / |acc|^2 is recovered from the velocities, so the
// kicks themselves need not report it.
#include <cstddef>
#include <vector>

#include "psph/core/particles.hpp"

namespace psph {

struct KickEnergy {
  double driving_work = 0.0;  // sum m drive_acc . (v_a + v_b) / 2 tau
  double heat_removed = 0.0;  // sum m heat_removed tau
};

class DrivingWork {
 public:
  // Remembers the velocities of the particles [0, owned).
  void before(const Particles& p, std::size_t owned);
  // The energy exchanged in the kicks since before() by this rank's particles (each term 0 when
  // p does not hold its field: drive_acc, heat_removed).
  KickEnergy after(const Particles& p) const;

 private:
  Vec3Field vel_;
};

}  // namespace psph
