#include "psph/turbulence/driving_work.hpp"

namespace psph {

void DrivingWork::before(const Particles& p, std::size_t owned) {
  for (int a = 0; a < 3; ++a) vel_[a].assign(p.vel[a].begin(), p.vel[a].begin() + owned);
}

KickEnergy DrivingWork::after(const Particles& p) const {
  KickEnergy e;
  const bool driven = p.optional.driving, bath = p.optional.isothermal;  // the fields held
  for (std::size_t i = 0; i < vel_[0].size(); ++i) {
    double dv_acc = 0.0, acc2 = 0.0, drive_vbar = 0.0;
    for (int a = 0; a < 3; ++a) {
      dv_acc += (p.vel[a][i] - vel_[a][i]) * p.acc[a][i];
      acc2 += p.acc[a][i] * p.acc[a][i];
      if (driven) drive_vbar += p.drive_acc[a][i] * 0.5 * (p.vel[a][i] + vel_[a][i]);
    }
    if (!(acc2 > 0.0)) continue;
    const double tau = dv_acc / acc2;
    if (driven) e.driving_work += p.mass[i] * drive_vbar * tau;
    if (bath) e.heat_removed += p.mass[i] * p.heat_removed[i] * tau;
  }
  return e;
}

}  // namespace psph
