#include "psph/turbulence/turbulence_driving.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "psph/core/constants.hpp"
#include "psph/turbulence/driving_modes.hpp"

namespace psph {

namespace {

// sigma of each OU component for an expected mean |a|^2 of a_rms^2 over `modes` modes.
double component_sigma(const DrivingConfig& cfg, std::size_t modes) {
  const double z = cfg.solenoidal_weight;
  const double trace = 2.0 * z * z + (1.0 - z) * (1.0 - z);  // tr(P_zeta^T P_zeta)
  return cfg.acceleration / std::sqrt(static_cast<double>(modes) * trace);
}

std::size_t checked_count(const std::vector<std::array<int, 3>>& modes) {
  if (modes.empty()) throw std::invalid_argument("TurbDriveKMin/TurbDriveKMax: no mode in the band");
  return 6 * modes.size();
}

}  // namespace

TurbulenceDriving::TurbulenceDriving(const DrivingConfig& cfg, const Box& box, double start_time)
    : cfg_(cfg), start_time_(start_time), modes_(driven_modes(cfg.k_min, cfg.k_max)),
      ou_(checked_count(modes_), component_sigma(cfg, modes_.size()), cfg.correlation_time,
          cfg.seed),
      b_(modes_.size()), c_(modes_.size()), reach_(static_cast<int>(std::floor(cfg.k_max))) {
  if (reach_ > max_reach) throw std::invalid_argument("TurbDriveKMax: above 32");
  for (int a = 0; a < 3; ++a) k_unit_[a] = 2.0 * constants::pi / box.size[a];
  project();
}

// b_k = P_zeta(k) u_k, c_k = P_zeta(k) s_k (Federrath et al. 2010, eq. 6).
void TurbulenceDriving::project() {
  const std::span<const double> v = ou_.values();
  const double z = cfg_.solenoidal_weight;
  for (std::size_t m = 0; m < modes_.size(); ++m) {
    std::array<double, 3> k{};
    double k2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      k[a] = modes_[m][a] * k_unit_[a];
      k2 += k[a] * k[a];
    }
    for (int part = 0; part < 2; ++part) {
      const double* u = v.data() + 6 * m + 3 * part;
      const double k_dot_u = k[0] * u[0] + k[1] * u[1] + k[2] * u[2];
      std::array<double, 3>& out = part == 0 ? b_[m] : c_[m];
      for (int a = 0; a < 3; ++a) {
        const double parallel = k[a] * k_dot_u / k2;
        out[a] = z * (u[a] - parallel) + (1.0 - z) * parallel;
      }
    }
  }
}

void TurbulenceDriving::advance_to(double t) {
  bool changed = false;
  while (start_time_ + static_cast<double>(updates_ + 1) * cfg_.update_time <= t) {
    ou_.advance(cfg_.update_time);
    ++updates_;
    changed = true;
  }
  if (changed) project();
}

// e^{i n k_unit x} for n = -reach ... reach at [n + reach], by repeated products of e^{i k_unit x}
// (three sin/cos per particle instead of two per mode).
void TurbulenceDriving::axis_phases(double x, int axis, Phase* out) const {
  const int reach = reach_;
  out[reach] = {1.0, 0.0};
  const Phase base{std::cos(k_unit_[axis] * x), std::sin(k_unit_[axis] * x)};
  for (int n = 1; n <= reach; ++n) {
    const Phase& prev = out[reach + n - 1];
    out[reach + n] = {prev.re * base.re - prev.im * base.im, prev.re * base.im + prev.im * base.re};
    out[reach - n] = {out[reach + n].re, -out[reach + n].im};
  }
}

std::array<double, 3> TurbulenceDriving::acceleration(double x, double y, double z) const {
  std::array<Phase, 3 * (2 * max_reach + 1)> phases;
  const std::size_t stride = 2 * reach_ + 1;
  axis_phases(x, 0, phases.data());
  axis_phases(y, 1, phases.data() + stride);
  axis_phases(z, 2, phases.data() + 2 * stride);
  std::array<double, 3> acc{};
  for (std::size_t m = 0; m < modes_.size(); ++m) {
    const Phase& px = phases[modes_[m][0] + reach_];
    const Phase& py = phases[stride + modes_[m][1] + reach_];
    const Phase& pz = phases[2 * stride + modes_[m][2] + reach_];
    const double re_xy = px.re * py.re - px.im * py.im, im_xy = px.re * py.im + px.im * py.re;
    const double cs = re_xy * pz.re - im_xy * pz.im;  // cos(k.x)
    const double sn = re_xy * pz.im + im_xy * pz.re;  // sin(k.x)
    for (int a = 0; a < 3; ++a) acc[a] += b_[m][a] * cs + c_[m][a] * sn;
  }
  return acc;
}

void TurbulenceDriving::add_accelerations(Particles& p, std::span<const std::uint32_t> which) const {
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < which.size(); ++k) {
    const std::uint32_t i = which[k];
    const std::array<double, 3> a = acceleration(p.pos[0][i], p.pos[1][i], p.pos[2][i]);
    for (int d = 0; d < 3; ++d) {
      p.drive_acc[d][i] = a[d];
      p.acc[d][i] += a[d];
    }
  }
}

double TurbulenceDriving::mean_square() const {
  double sum = 0.0;
  for (std::size_t m = 0; m < modes_.size(); ++m)
    for (int a = 0; a < 3; ++a) sum += 0.5 * (b_[m][a] * b_[m][a] + c_[m][a] * c_[m][a]);
  return sum;
}

std::vector<std::byte> TurbulenceDriving::state() const {
  std::vector<std::byte> out(sizeof(long));
  std::memcpy(out.data(), &updates_, sizeof(long));
  const std::vector<std::byte> ou = ou_.state();
  out.insert(out.end(), ou.begin(), ou.end());
  return out;
}

void TurbulenceDriving::restore(std::span<const std::byte> saved) {
  if (saved.size() < sizeof(long)) throw std::invalid_argument("driving state too short");
  std::memcpy(&updates_, saved.data(), sizeof(long));
  ou_.restore(saved.subspan(sizeof(long)));
  project();
}

}  // namespace psph
