#pragma once
// Stochastic large-scale driving of turbulence in a periodic box (Eswaran & Pope 1988; Schmidt
// et al. 2009, A&A 494, 127; Federrath et al. 2010, A&A 512, A81; Price & Federrath 2010; for SPH
// Bauer & Springel 2012, MNRAS 423, 2558). For each driven wavevector k (driving_modes.hpp) two
// real 3-vectors u_k, s_k follow Ornstein-Uhlenbeck processes (ou_process.hpp); the acceleration
//   a(x) = sum_k P_zeta(k) [u_k cos(k.x) + s_k sin(k.x)],
//   P_zeta(k) = zeta (I - k k / k^2) + (1 - zeta) k k / k^2       (Federrath et al. 2010, eq. 6)
// is solenoidal for zeta = 1 (div a = 0) and compressive for zeta = 0 (curl a = 0). Each OU
// component has variance sigma^2 with sigma^2 = a_rms^2 / (M (2 zeta^2 + (1 - zeta)^2)), M the
// number of modes, so that the expected mean of |a|^2 over the box is a_rms^2 (each mode adds
// (|P u|^2 + |P s|^2) / 2, and E|P u|^2 = sigma^2 tr(P^T P) = sigma^2 (2 zeta^2 + (1 - zeta)^2)).
//
// The field changes only at the update times t_0 + j dt_u (TurbDriveUpdateTime), where each OU
// value takes its exact update over dt_u, and is constant in between; a particle's acceleration
// is a pure function of the update count and its position. The state is a few hundred numbers
// and the generator, evolved alike on every rank, so the driving is bitwise the same on any rank
// count and continues bitwise from a restart set (state(), restore()).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/particles.hpp"
#include "psph/turbulence/driving_config.hpp"
#include "psph/turbulence/ou_process.hpp"

namespace psph {

class TurbulenceDriving {
 public:
  // Throws std::invalid_argument if the band holds no mode.
  TurbulenceDriving(const DrivingConfig& cfg, const Box& box, double start_time);

  // Makes every update due at or before time t (t never decreases).
  void advance_to(double t);
  long updates() const { return updates_; }
  std::size_t mode_count() const { return modes_.size(); }
  const std::vector<std::array<int, 3>>& modes() const { return modes_; }
  // The projected amplitudes of mode m: cosine part (b) and sine part (c).
  const std::array<double, 3>& cosine_amplitude(std::size_t m) const { return b_[m]; }
  const std::array<double, 3>& sine_amplitude(std::size_t m) const { return c_[m]; }

  std::array<double, 3> acceleration(double x, double y, double z) const;
  // drive_acc of the particles `which` = the driving acceleration at their positions, and acc +=
  // it.
  void add_accelerations(Particles& p, std::span<const std::uint32_t> which) const;
  // The mean of |a|^2 over the box of the current field: sum_k (|b_k|^2 + |c_k|^2) / 2.
  double mean_square() const;

  // OU state and update count (restart sets); restore() takes a state() of the same config.
  std::vector<std::byte> state() const;
  void restore(std::span<const std::byte> saved);

 private:
  void project();
  struct Phase {
    double re, im;
  };
  void axis_phases(double x, int axis, Phase* out) const;

  DrivingConfig cfg_;
  std::array<double, 3> k_unit_;  // 2 pi / L per axis
  double start_time_;
  long updates_ = 0;
  std::vector<std::array<int, 3>> modes_;
  OrnsteinUhlenbeck ou_;  // 6 per mode: u_k (3), then s_k (3)
  std::vector<std::array<double, 3>> b_, c_;
  static constexpr int max_reach = 32;  // TurbDriveKMax <= 32 (registry)
  int reach_;                           // largest |n_a| of a mode
};

}  // namespace psph
