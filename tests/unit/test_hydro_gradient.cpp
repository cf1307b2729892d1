// The gradient test (docs/equations.md): x held fixed and every h re-solved from the constraint
// (Hopkins 2012 eq. 3) to machine precision, m_i dv_i/dt = sum_j P_j d(dV_j)/d(r_i). The right
// side is evaluated here by central finite differences of brute-force kernel-sum volumes
// (all particles, minimum image; no code under test involved except the kernel shape), the
// left side is the code's force loop with the viscosity off. The isothermal schemes are the
// limit gamma = 1, A = c_s^2 of the entropy formulations (docs/equations.md): x = m c_s^2
// (pressure-entropy) or m, P = c_s^2 m / dV.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "psph/kernels/kernel.hpp"
#include "test_hydro_fixtures.hpp"

namespace psph::test {
namespace {

// The exponent of P = A rho_bar^gamma: 1 for isothermal gas.
double eos_gamma(const HydroConfig& cfg) {
  return cfg.eos == EquationOfState::isothermal ? 1.0 : cfg.gamma;
}

// Kernel-sum volumes dV_j = x_j / y_j(h_j) by brute force, for given positions.
class ReferenceVolumes {
 public:
  ReferenceVolumes(const Particles& p, const Box& box, const HydroConfig& cfg)
      : box_(box), num_ngb_(cfg.num_ngb), x_(p.size()), xtilde_(p.size()) {
    const double gamma = eos_gamma(cfg);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double thermal = p.entropy[i];  // == internal_energy in these ICs (or c_s^2)
      // x_i of Hopkins (2012) eq. 14, 15, 19 (docs/equations.md table)
      x_[i] = cfg.formulation == SphFormulation::pressure_energy
                  ? (gamma - 1.0) * p.mass[i] * thermal
              : cfg.formulation == SphFormulation::pressure_entropy
                  ? p.mass[i] * std::pow(thermal, 1.0 / gamma)
                  : p.mass[i];
      xtilde_[i] = cfg.h_weight == SmoothingLengthWeight::same ? x_[i] : 1.0;
    }
  }

  // dV_j with h_j solved by bisection down to adjacent doubles, starting near h_guess.
  double volume(const Vec3Field& pos, std::size_t j, double h_guess,
                double* h_out = nullptr) const {
    std::vector<double> r(x_.size());
    for (std::size_t k = 0; k < r.size(); ++k) {
      double r2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double d = box_.wrap(pos[a][j] - pos[a][k], a);
        r2 += d * d;
      }
      r[k] = std::sqrt(r2);
    }
    double lo = 0.5 * h_guess, hi = 2.0 * h_guess;
    while (neighbour_number(r, j, lo) > num_ngb_) lo *= 0.5;
    while (neighbour_number(r, j, hi) < num_ngb_) hi *= 2.0;
    for (double mid = 0.5 * (lo + hi); mid > lo && mid < hi; mid = 0.5 * (lo + hi))
      (neighbour_number(r, j, mid) < num_ngb_ ? lo : hi) = mid;
    const double h = 0.5 * (lo + hi);
    if (h_out) *h_out = h;
    double y = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) y += x_[k] * kernel_w<CubicSpline>(r[k], 1.0 / h);
    return x_[j] / y;
  }

 private:
  double neighbour_number(const std::vector<double>& r, std::size_t j, double h) const {
    double s = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k)
      s += xtilde_[k] * kernel_w<CubicSpline>(r[k], 1.0 / h);
    return 4.0 * constants::pi / 3.0 * h * h * h * s / xtilde_[j];  // Hopkins 2012 eq. 3
  }

  Box box_;
  double num_ngb_;
  std::vector<double> x_, xtilde_;
};

struct GradientCase {
  Particles p;
  Box box;
  HydroConfig cfg;
};

GradientCase make_case(const Scheme& scheme, bool grad_h_terms) {
  std::mt19937_64 rng(20120601);
  GradientCase c{stretched_lattice(8, 0.8, 0.3, rng), Box{{1.0, 1.0, 1.0}, true},
                 inviscid(config_for(scheme))};
  c.cfg.grad_h_terms = grad_h_terms;
  vary_masses_and_thermal(c.p, rng);
  guess_h(c.p, 1.0, c.cfg.num_ngb);
  start_state(c.p, c.cfg);
  auto solver = make_hydro_solver(c.cfg);
  Octree tree;
  evaluate(*solver, c.p, tree, c.box);
  return c;
}

// Largest |F_code - F_fd| / |F_fd| over a spread of particles.
double max_gradient_error(const GradientCase& c) {
  const Particles& p = c.p;
  const ReferenceVolumes ref(p, c.box, c.cfg);
  std::vector<double> pressure(p.size()), h(p.size());
  const double gamma = eos_gamma(c.cfg);
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double rho_bar = p.mass[j] / ref.volume(p.pos, j, p.h[j], &h[j]);
    // P = (gamma-1) u m / dV or A (m / dV)^gamma (Hopkins 2012 §2.1)
    pressure[j] = c.cfg.formulation == SphFormulation::pressure_energy
                      ? (gamma - 1.0) * p.entropy[j] * rho_bar
                      : p.entropy[j] * std::pow(rho_bar, gamma);
    // Roundoff check: the code's h solve (tolerance 1e-10 on N ~ 32) agrees to ~1e-12.
    EXPECT_NEAR(p.h[j], h[j], 1e-9 * h[j]);
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); i += p.size() / 12) {
    const double eps = 1e-5 * h[i];  // truncation (eps/h)^2 ~ 1e-10, roundoff 1e-16 h/eps ~ 1e-11
    std::array<double, 3> f{};
    for (int a = 0; a < 3; ++a) {
      Vec3Field plus = p.pos, minus = p.pos;
      plus[a][i] += eps, minus[a][i] -= eps;
      for (std::size_t j = 0; j < p.size(); ++j) {
        double r2 = 0.0;
        for (int b = 0; b < 3; ++b) r2 += std::pow(c.box.wrap(p.pos[b][i] - p.pos[b][j], b), 2);
        if (j != i && std::sqrt(r2) >= h[j] + 2.0 * eps) continue;  // dV_j independent of r_i
        const double d_volume = ref.volume(plus, j, h[j]) - ref.volume(minus, j, h[j]);
        f[a] += pressure[j] * d_volume / (2.0 * eps);
      }
    }
    const std::array<double, 3> code{p.mass[i] * p.acc[0][i], p.mass[i] * p.acc[1][i],
                                     p.mass[i] * p.acc[2][i]};
    const double diff = std::hypot(code[0] - f[0], code[1] - f[1], code[2] - f[2]);
    worst = std::max(worst, diff / std::hypot(f[0], f[1], f[2]));
  }
  return worst;
}

class HydroGradient : public testing::TestWithParam<Scheme> {};

TEST_P(HydroGradient, ForceIsTheGradientOfTheThermalEnergy) {
  const GradientCase c = make_case(GetParam(), true);
  const auto [h_min, h_max] = std::minmax_element(c.p.h.begin(), c.p.h.end());
  ASSERT_GE(*h_max / *h_min, 2.0) << "the set-up must exercise the grad-h terms";
  ASSERT_LT(*h_max, 0.5) << "kernels must be smaller than half the periodic box";
  const double err = max_gradient_error(c);
  std::printf("[ gradient ] %-34s h_max/h_min = %.2f  max relative error = %.2e\n",
              GetParam().name.c_str(), *h_max / *h_min, err);
  // Central differences with eps = 1e-5 h: truncation ~1e-10 (measured: the error falls 100x
  // from eps = 1e-4 h), roundoff ~1e-11; 1e-6 leaves a wide margin.
  EXPECT_LE(err, 1e-6);
}

// Power of the test: without the grad-h terms (f_ij = 1) the force is not the gradient, and the
// test must see it (the grad-h correction is O(1e-2..1e-1) of the force on this set-up).
TEST_P(HydroGradient, DetectsMissingGradHTerms) {
  const double err = max_gradient_error(make_case(GetParam(), false));
  std::printf("[ gradient ] %-34s without grad-h terms: max relative error = %.2e\n",
              GetParam().name.c_str(), err);
  EXPECT_GT(err, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(SixSchemes, HydroGradient, testing::ValuesIn(exact_schemes()),
                         scheme_name);
INSTANTIATE_TEST_SUITE_P(Isothermal, HydroGradient, testing::ValuesIn(isothermal_schemes()),
                         scheme_name);

}  // namespace
}  // namespace psph::test
