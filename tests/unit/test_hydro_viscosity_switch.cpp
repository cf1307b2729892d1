// The Cullen & Dehnen (2010) viscosity switch (ArtViscScheme cullen-dehnen): its formulas on
// their own, and through the density loop on a cubic lattice with prescribed velocity and
// acceleration fields whose d(div v)/dt is known exactly: alpha jumps to alpha_max in one
// evaluation in a strongly decelerated converging flow, stays at alpha_min in a uniform flow
// (where it decays at the stated rate), a solid-body rotation and a pure shear.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <random>

#include "psph/hydro/viscosity_switch.hpp"
#include "test_hydro_fixtures.hpp"

namespace psph::test {
namespace {

using Field = std::function<std::array<double, 3>(const std::array<double, 3>&)>;

// Offset from the box centre; the prescribed fields are linear in it.
std::array<double, 3> centred(const std::array<double, 3>& r) {
  return {r[0] - 0.5, r[1] - 0.5, r[2] - 0.5};
}

HydroConfig switch_config() {
  HydroConfig cfg = config_for({SphFormulation::pressure_entropy, SmoothingLengthWeight::number,
                                "pressure_entropy_number"});
  cfg.viscosity.scheme = ViscosityScheme::cullen_dehnen;
  cfg.viscosity.alpha = 2.0;  // alpha_max
  cfg.viscosity.alpha_min = 0.05;
  cfg.viscosity.decay_factor = 10.0;
  return cfg;
}

// A 16^3 cubic lattice in the periodic unit box (rho = 1, A = 1) with v = velocity(r) and
// a = acceleration(r), after one density evaluation.
struct LatticeFlow {
  Particles p;
  HydroConfig cfg;
};

LatticeFlow density_of_flow(const HydroConfig& cfg, const Field& velocity,
                            const Field& acceleration) {
  std::mt19937_64 rng(2010);
  LatticeFlow f{stretched_lattice(16, 0.0, 0.0, rng), cfg};
  Particles& p = f.p;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::array<double, 3> r{p.pos[0][i], p.pos[1][i], p.pos[2][i]};
    const std::array<double, 3> v = velocity(r), a = acceleration(r);
    for (int c = 0; c < 3; ++c) p.vel[c][i] = v[c], p.acc[c][i] = a[c];
    p.mass[i] = 1.0 / static_cast<double>(p.size());
    p.entropy[i] = 1.0;
  }
  guess_h(p, 1.0, cfg.num_ngb);
  start_state(p, cfg);
  const Box box{{1.0, 1.0, 1.0}, true};
  Octree tree;
  tree.build(p.pos, p.h, p.mass, box);
  make_hydro_solver(cfg)->density(p, tree, box, all_indices(p));
  return f;
}

// Particles whose whole kernel sees the linear fields (the periodic wrap makes them jump at the
// box faces, more than h away).
std::vector<std::uint32_t> interior(const Particles& p) {
  std::vector<std::uint32_t> inside;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    bool ok = true;
    for (int c = 0; c < 3; ++c) ok = ok && std::abs(p.pos[c][i] - 0.5) < 0.5 - 1.05 * p.h[i];
    if (ok) inside.push_back(i);
  }
  return inside;
}

TEST(ViscositySwitch, DivergenceRateOfARotationHeldByItsCentripetalForceIsZero) {
  // v = Omega e_z x r: V_xy = Omega, V_yx = -Omega, tr(V V) = -2 Omega^2; a = -Omega^2 r_perp:
  // div a = -2 Omega^2. A steady rotation does not compress: d(div v)/dt = 0 to roundoff.
  const double omega = 3.0;
  const VelocityGradient v{0.0, omega, 0.0, -omega, 0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_NEAR(divergence_rate(-2.0 * omega * omega, v), 0.0, 1e-14);
  // Free-streaming isotropic compression v = -s r: d(div v)/dt = -3 s^2 (div v = -3s/(1 - st)).
  const double s = 0.7;
  const VelocityGradient c{-s, 0.0, 0.0, 0.0, -s, 0.0, 0.0, 0.0, -s};
  EXPECT_NEAR(divergence_rate(0.0, c), -3.0 * s * s, 1e-15);
}

TEST(ViscositySwitch, LocalAlphaIsBoundedByAlphaMaxAndVanishesWithoutCompression) {
  const double alpha_max = 2.0, h = 0.1, v_sig = 1.5;
  EXPECT_EQ(cullen_dehnen_alpha_loc(alpha_max, h, v_sig, 0.0, 1.0), 0.0);
  EXPECT_EQ(cullen_dehnen_alpha_loc(alpha_max, h, v_sig, 5.0, 1.0), 0.0);  // divergence growing
  EXPECT_EQ(cullen_dehnen_alpha_loc(alpha_max, h, v_sig, -5.0, 0.0), 0.0);  // limiter: pure shear
  // h^2 A = v_sig^2: half of alpha_max (CD10 eq. 14).
  const double rate = -v_sig * v_sig / (h * h);
  EXPECT_NEAR(cullen_dehnen_alpha_loc(alpha_max, h, v_sig, rate, 1.0), 0.5 * alpha_max, 1e-15);
  double previous = 0.0;
  for (double r = -1.0; r > -1e12; r *= 10.0) {  // monotone towards alpha_max
    const double a = cullen_dehnen_alpha_loc(alpha_max, h, v_sig, r, 1.0);
    EXPECT_GT(a, previous);
    EXPECT_LE(a, alpha_max);
    previous = a;
  }
  // alpha_max - alpha_loc = alpha_max v_sig^2 / (v_sig^2 + h^2 A) = 4.5e-9 at the last rate.
  EXPECT_NEAR(previous, alpha_max, 1e-8);
}

TEST(ViscositySwitch, ConvergingDeceleratedFlowRaisesAlphaToAlphaMaxInOneEvaluation) {
  // v_x = -s x, a_x = -k x: d(div v)/dt = -k - s^2, Balsara factor 1 - O(1e-3). The code's
  // v_sig = c + s max|dx| lies in [c, c + s h]. Bounds: alpha_loc for those v_sig and for
  // +-10% on the rate (a generous bound on the SPH gradient error of a linear field on a
  // lattice); h^2 k ~ 150 v_sig^2 makes both bounds within 0.2% of alpha_max.
  const double s = 1.0, k = 1.0e4, alpha_max = 2.0;
  const auto flow = density_of_flow(
      switch_config(), [&](const auto& r) { return std::array{-s * centred(r)[0], 0.0, 0.0}; },
      [&](const auto& r) { return std::array{-k * centred(r)[0], 0.0, 0.0}; });
  const Particles& p = flow.p;
  const std::vector<std::uint32_t> inside = interior(p);
  ASSERT_GT(inside.size(), 100u);
  for (const std::uint32_t i : inside) {
    const double c = p.sound_speed[i], h = p.h[i], rate = -k - s * s;
    const double lower = cullen_dehnen_alpha_loc(alpha_max, h, c + s * h, 0.9 * rate, 0.99);
    const double upper = cullen_dehnen_alpha_loc(alpha_max, h, c, 1.1 * rate, 1.0);
    ASSERT_GT(lower, 0.98 * alpha_max);
    EXPECT_GE(p.alpha[i], lower) << "particle " << i;
    EXPECT_LE(p.alpha[i], upper) << "particle " << i;
  }
}

TEST(ViscositySwitch, UniformFlowKeepsAlphaAndItDecaysAtTheStatedRate) {
  // A uniform translation has no velocity gradient and no acceleration: no source, so alpha
  // keeps its value through the density loop, then relaxes as alpha_min + (alpha_0 - alpha_min)
  // exp(-dt / tau), tau = ArtViscDecayTime h / c, to roundoff (one exp per particle).
  HydroConfig cfg = switch_config();
  auto flow = density_of_flow(
      cfg, [](const auto&) { return std::array{0.3, -0.2, 0.1}; },
      [](const auto&) { return std::array{0.0, 0.0, 0.0}; });
  Particles& p = flow.p;
  for (double a : p.alpha) ASSERT_EQ(a, cfg.viscosity.alpha_min);  // initialize_alpha: alpha_min
  std::fill(p.alpha.begin(), p.alpha.end(), 1.5);
  auto again = p;  // a second density evaluation must not move alpha either
  const double dt = 0.02;
  evolve_alpha(p, all_indices(p), equal_steps(p.size(), dt), cfg.viscosity);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double tau = cfg.viscosity.decay_factor * p.h[i] / p.sound_speed[i];
    const double expected = 0.05 + (1.5 - 0.05) * std::exp(-dt / tau);
    EXPECT_NEAR(p.alpha[i], expected, 1e-14) << "particle " << i;
  }
  const Box box{{1.0, 1.0, 1.0}, true};
  Octree tree;
  tree.build(again.pos, again.h, again.mass, box);
  make_hydro_solver(cfg)->density(again, tree, box, all_indices(again));
  for (double a : again.alpha) EXPECT_EQ(a, 1.5);
}

TEST(ViscositySwitch, NoSourceInSolidBodyRotationOrPureShearWithTheLimiter) {
  // Both flows have div v = 0 exactly, pair by pair for the rotation and by the lattice's
  // mirror symmetry for the shear, so the Balsara limiter is ~1e-16 and alpha stays alpha_min.
  const double omega = 2.0, shear = 3.0;
  const Field rotation = [&](const auto& r) {
    const auto d = centred(r);
    return std::array{-omega * d[1], omega * d[0], 0.0};
  };
  const Field centripetal = [&](const auto& r) {
    const auto d = centred(r);
    return std::array{-omega * omega * d[0], -omega * omega * d[1], 0.0};
  };
  const Field sheared = [&](const auto& r) { return std::array{shear * centred(r)[1], 0.0, 0.0}; };
  const Field none = [](const auto&) { return std::array{0.0, 0.0, 0.0}; };
  for (const auto& [v, a] : {std::pair{rotation, centripetal}, std::pair{sheared, none}}) {
    const auto flow = density_of_flow(switch_config(), v, a);
    for (const std::uint32_t i : interior(flow.p))
      EXPECT_NEAR(flow.p.alpha[i], 0.05, 1e-12) << "particle " << i;
  }
}

TEST(ViscositySwitch, OtherSchemesLeaveAlphaToTheIntegrator) {
  // Morris-Monaghan and constant: the density loop never writes alpha, even in the flow that
  // drives the Cullen-Dehnen alpha to its maximum.
  using S = ViscosityScheme;
  for (const S scheme : {S::morris_monaghan, S::constant}) {
    HydroConfig cfg = switch_config();
    cfg.viscosity.scheme = scheme;
    const auto flow = density_of_flow(
        cfg, [](const auto& r) { return std::array{-centred(r)[0], 0.0, 0.0}; },
        [](const auto& r) { return std::array{-1e4 * centred(r)[0], 0.0, 0.0}; });
    for (double a : flow.p.alpha) EXPECT_EQ(a, cfg.viscosity.alpha);
  }
}

// Viscous heating dA/dt (pressure-entropy: viscosity is its only source) of the interior of a
// converging, sheared linear flow (div v = -1, |curl v| = 3), with every alpha fixed at 1 after
// the density loop, for a scheme with BalsaraSwitch on or off. (A linear flow has no net viscous
// acceleration in the interior: mirror-image pairs cancel; their heating adds.)
std::vector<double> sheared_inflow_heating(ViscosityScheme scheme, bool balsara) {
  HydroConfig cfg = switch_config();
  cfg.viscosity.scheme = scheme;
  cfg.viscosity.balsara = balsara;
  auto flow = density_of_flow(
      cfg, [](const auto& r) { return std::array{-centred(r)[0] + 3.0 * centred(r)[1], 0.0, 0.0}; },
      [](const auto&) { return std::array{0.0, 0.0, 0.0}; });
  Particles& p = flow.p;
  std::fill(p.alpha.begin(), p.alpha.end(), 1.0);
  const Box box{{1.0, 1.0, 1.0}, true};
  Octree tree;
  tree.build(p.pos, p.h, p.mass, box);
  make_hydro_solver(cfg)->forces(p, tree, box, all_indices(p));
  std::vector<double> heating;
  for (const std::uint32_t i : interior(p)) heating.push_back(p.dthermal_dt[i]);
  return heating;
}

TEST(ViscositySwitch, CullenDehnenPairsCarryNoSecondShearLimiter) {
  // With alpha given, the Cullen-Dehnen pair viscosity must not depend on BalsaraSwitch (its
  // limiter acts through xi in the source only): the same operations, so bit for bit.
  // Morris-Monaghan multiplies each pair by the Balsara factor |div v| / (|div v| + |curl v|),
  // 1/4 here up to the lattice's estimate of the gradients, so its heating must shrink ~4x.
  using S = ViscosityScheme;
  EXPECT_EQ(sheared_inflow_heating(S::cullen_dehnen, true),
            sheared_inflow_heating(S::cullen_dehnen, false));
  const std::vector<double> limited = sheared_inflow_heating(S::morris_monaghan, true);
  const std::vector<double> full = sheared_inflow_heating(S::morris_monaghan, false);
  double n_limited = 0.0, n_full = 0.0;
  for (std::size_t k = 0; k < full.size(); ++k) n_limited += std::abs(limited[k]), n_full += std::abs(full[k]);
  EXPECT_GT(n_full, 0.0);
  EXPECT_NEAR(n_limited / n_full, 0.25, 0.05);
}

}  // namespace
}  // namespace psph::test
