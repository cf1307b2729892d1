// The pieces of TreePM gravity in a periodic cube: the split's pair and node terms, and the Ewald
// reference itself (against the two-body limit and its own split). The mesh and the whole of
// TreePM against Ewald: test_parallel_tree_pm.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "psph/app/gravity_config_from_params.hpp"
#include "psph/core/constants.hpp"
#include "psph/core/error.hpp"
#include "psph/params/reader.hpp"
#include "test_periodic_gravity_fixtures.hpp"
#include "psph/gravity/ewald.hpp"
#include "psph/gravity/force_split.hpp"
#include "psph/gravity/short_range_table.hpp"
#include "psph/gravity/short_range_terms.hpp"

namespace psph::gravity {
namespace {

constexpr double pi = constants::pi;

using test::difference;
using test::magnitude;
using test::random_cube;
using test::Sources;

std::vector<std::uint32_t> first(std::size_t n) {
  std::vector<std::uint32_t> t(n);
  std::iota(t.begin(), t.end(), 0u);
  return t;
}

TEST(TreePmSplit, ShortRangePairIsTheGradientOfItsPotentialAndCompletesTheSoftenedPair) {
  const double alpha = 3.0, h = 0.1, gm = 2.0;
  for (double r : {1e-4, 0.03, 0.07, 0.1, 0.2, 0.5, 1.2}) {
    const PairTerm p = short_range_pair(gm, r * r, h, alpha);
    const LongRangeTerm l = long_range_term(r, alpha);
    const PairTerm soft = softened_pair(gm, r * r, h);
    // Short plus long is the softened pair: exact inside h (the construction), to roundoff of
    // erf + erfc = 1 outside it.
    EXPECT_NEAR(p.factor + gm * l.factor, soft.factor, 1e-13 * soft.factor) << r;
    EXPECT_NEAR(p.potential - gm * l.potential, soft.potential, 1e-13 * std::abs(soft.potential));
    // The force is -dphi/dr (central differences of step dr = 1e-4 max(r, h): truncation
    // ~ (dr / h)^2 / 6 ~ 1e-8 relative, roundoff ~ 1e-16 |phi| / dr below that).
    const double dr = 1e-4 * std::max(r, h);
    if (std::abs(r - h) < 2 * dr) continue;
    const double dphi = (short_range_pair(gm, (r + dr) * (r + dr), h, alpha).potential -
                         short_range_pair(gm, (r - dr) * (r - dr), h, alpha).potential) /
                        (2 * dr);
    EXPECT_NEAR(-p.factor * r, -dphi, 1e-7 * std::abs(dphi) + 1e-9) << r;
  }
  // The Taylor branch of the long-range term joins erf's at u = 1e-3: the series' first neglected
  // term is ~u^4 = 1e-12, erf's branch loses ~1e-16 / u^2 = 1e-10 to the cancellation of its two
  // O(u) terms, the function itself changes by 1e-15 between u (1 -+ 1e-9).
  const LongRangeTerm below = long_range_term((1.0 - 1e-9) * 1e-3 / alpha, alpha);
  const LongRangeTerm above = long_range_term((1.0 + 1e-9) * 1e-3 / alpha, alpha);
  EXPECT_NEAR(below.factor, above.factor, 1e-9 * above.factor);
  EXPECT_NEAR(below.potential, above.potential, 1e-9 * above.potential);
}

TEST(TreePmSplit, TailMomentOfErfcIsItsIntegral) {
  // I(x) = int_x^inf u erfc(u) du against Simpson's rule on [x, x + 8] (the rest is below
  // erfc(8) ~ 1e-29), 4000 intervals: error <= 8 h^4 max |f^(4)| / 180 = 7e-13 max |f^(4)|,
  // and |f^(4)| of u erfc(u) stays below 10.
  for (double x : {0.0, 0.5, 2.25, 3.0}) {
    const int n = 4000;
    const double h = 8.0 / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double u = x + i * h, w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      sum += w * u * std::erfc(u);
    }
    EXPECT_NEAR(erfc_tail_moment(x), sum * h / 3.0, 1e-11) << x;
  }
  EXPECT_DOUBLE_EQ(erfc_tail_moment(0.0), 0.25);
}

TEST(TreePmSplit, TableOfTheFactorsIsTheFunctionsWithinTheInterpolationError) {
  // Linear interpolation errs by at most du^2 / 8 max |f''| (du = 5e-4): 5e-8 for erfc and s1
  // (|f''| <= 1.5), 2e-6 for s2 and s3 (|f''| < 60); beyond the table the functions themselves.
  const ShortRangeTable table(2.25);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 2.3);
  for (int i = 0; i < 2000; ++i) {
    const double x = u(rng);
    const ShortRangeFactors a = table(x), b = short_range_factors(x);
    EXPECT_NEAR(a.erfc_u, b.erfc_u, 5e-8) << x;
    EXPECT_NEAR(a.s1, b.s1, 5e-8) << x;
    EXPECT_NEAR(a.s2, b.s2, 2e-6) << x;
    EXPECT_NEAR(a.s3, b.s3, 2e-6) << x;
  }
  EXPECT_EQ(table(3.0).s1, short_range_factors(3.0).s1);
}

// A node of 20 random particles within a cube of side l, seen from distance r = 0.4 (2 r_s):
// the expansion's error against the direct sum of its pairs.
double node_error(double l, bool quadrupole) {
  const double alpha = 1.25, r = 0.4;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.5 * l, 0.5 * l);
  std::vector<std::array<double, 3>> x(20);
  double m = 0.0;
  std::array<double, 3> com{};
  for (auto& p : x) {
    p = {u(rng), u(rng), u(rng)};
    for (int a = 0; a < 3; ++a) com[a] += p[a] / 20;
    m += 1.0 / 20;
  }
  Quadrupole q{};
  double t = 0.0;
  for (auto& p : x) {
    const std::array<double, 3> d{p[0] - com[0], p[1] - com[1], p[2] - com[2]};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    q[0] += (3 * d[0] * d[0] - d2) / 20;
    q[1] += (3 * d[1] * d[1] - d2) / 20;
    q[2] += (3 * d[2] * d[2] - d2) / 20;
    q[3] += 3 * d[0] * d[1] / 20;
    q[4] += 3 * d[0] * d[2] / 20;
    q[5] += 3 * d[1] * d[2] / 20;
    t += d2 / 20;
  }
  const std::array<double, 3> target{com[0] + 0.6 * r, com[1] - 0.48 * r, com[2] + 0.64 * r};
  std::array<double, 3> exact{};
  for (auto& p : x) {
    const std::array<double, 3> d{target[0] - p[0], target[1] - p[1], target[2] - p[2]};
    const PairTerm pt = short_range_pair(1.0 / 20, d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 0.0,
                                         alpha);
    for (int a = 0; a < 3; ++a) exact[a] -= pt.factor * d[a];
  }
  const std::array<double, 3> y{target[0] - com[0], target[1] - com[1], target[2] - com[2]};
  const MultipoleTerm e = short_range_multipole(1.0, m, quadrupole ? q : Quadrupole{},
                                                quadrupole ? t : 0.0, y, r * r, alpha);
  return std::hypot(e.acc[0] - exact[0], e.acc[1] - exact[1], e.acc[2] - exact[2]) /
         std::hypot(exact[0], exact[1], exact[2]);
}

TEST(TreePmSplit, NodeExpansionErrorIsOfSecondOrderForTheMonopoleAndThirdWithTheQuadrupole) {
  // Halving l divides the error of an expansion truncated after order p by 2^(p+1): 4 for the
  // monopole (the dipole vanishes about the centre of mass), 8 with the second moments. Bounds
  // 3 and 6 leave room for the next order at l / r = 0.1 to 0.05.
  const double mono = node_error(0.04, false), mono_half = node_error(0.02, false);
  const double quad = node_error(0.04, true), quad_half = node_error(0.02, true);
  EXPECT_GT(mono / mono_half, 3.0);
  EXPECT_GT(quad / quad_half, 6.0);
  EXPECT_LT(quad, 0.2 * mono);
}

TEST(Ewald, TwoCloseBodiesFeelNewtonPlusTheNeutralisingBackground) {
  // The periodic Green's function near its pole is -1/r - 2 pi r^2 / (3 V) (cubic symmetry: no
  // quadrupole; the next term is O(r^4 / L^5)), so a_1 = -G m_2 x / r^3 + (4 pi / 3) G m_2 x / V:
  // at r = 0.01 L the neglected term is 1e-4 of the background's, itself 4e-6 of Newton's.
  Sources s;
  s.pos = {std::vector<double>{0.3, 0.306}, {0.5, 0.5}, {0.7, 0.708}};
  s.mass = {1.0, 2.0};
  s.h = {1e-6, 1e-6};
  const GravityResult e = ewald_gravity(s.pos, s.mass, s.h, 1.0, 1.0, first(2), 5.0);
  const std::array<double, 3> x{-0.006, 0.0, -0.008};
  const double r = 0.01;
  for (int a = 0; a < 3; ++a) {
    const double expected = -2.0 * x[a] / (r * r * r) + 4.0 * pi / 3.0 * 2.0 * x[a];
    EXPECT_NEAR(e.acc[a][0], expected, 1e-9 * 2.0 / (r * r)) << a;
  }
}

TEST(Ewald, IsIndependentOfItsSplit) {
  // Real and reciprocal parts trade places as alpha changes; their sum must not move beyond the
  // truncation of both (terms below 1e-16 of the leading ones): 1e-10 of the rms force.
  const Sources s = random_cube(300, 0.002, 3);
  const auto targets = first(30);
  const GravityResult a = ewald_gravity(s.pos, s.mass, s.h, 1.0, 1.0, targets, 4.5);
  const GravityResult b = ewald_gravity(s.pos, s.mass, s.h, 1.0, 1.0, targets, 9.0);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    EXPECT_LT(difference(a, i, b, i), 1e-10 * magnitude(b, i)) << i;
    EXPECT_NEAR(a.potential[i], b.potential[i], 1e-10 * std::abs(b.potential[i])) << i;
  }
}

// The run's TreePM settings: GADGET-2's defaults, and the one-line refusals of a box that is not a
// cube and of a cut-off beyond half the mesh (r_cut <= L / 2: one periodic image in reach).
TEST(TreePmParams, DefaultsAndRefusals) {
  const auto config = [](const std::string& extra, const Box& box) {
    const params::ParamSet p = params::parse_params(
        "InitCondFile ic.hdf5\nOutputDir out\nTimeMax 1\nPeriodicBoundariesOn 1\n"
        "SelfGravity 1\nSofteningGas 0.01\n" + extra, "run.param");
    return gravity_config_from_params(p, Units{3.085678e21, 1.989e43, 1e5}, box);
  };
  const Box cube{{2.0, 2.0, 2.0}, true};
  const GravityConfig c = config("PMGridSize 32\n", cube);
  EXPECT_EQ(c.tree_pm.grid, 32);
  EXPECT_EQ(c.tree_pm.asmth, 1.25);
  EXPECT_EQ(c.tree_pm.rcut, 4.5);
  EXPECT_EQ(c.tree_pm.assignment, MassAssignment::tsc);
  EXPECT_EQ(c.tree_pm.max_rms_displacement, 0.2);  // MaxRMSDisplacementFac, GADGET-2's default
  EXPECT_EQ(config("PMGridSize 32\nMaxRMSDisplacementFac 0.1\n", cube).tree_pm.max_rms_displacement,
            0.1);
  EXPECT_NEAR(force_split(c.tree_pm, 2.0).split_scale, 1.25 * 2.0 / 32, 1e-15);
  EXPECT_THROW(config("PMGridSize 32\n", Box{{2.0, 2.0, 1.0}, true}), InputError);
  EXPECT_THROW(config("PMGridSize 10\n", cube), InputError);  // 5.625 cells > 5
  EXPECT_NO_THROW(config("PMGridSize 10\nTreePMCutoff 4\n", cube));
  EXPECT_THROW(check_gravity_params(params::parse_params("InitCondFile ic.hdf5\nOutputDir out\n"
                                                         "TimeMax 1\nPeriodicBoundariesOn 1\n"
                                                         "SelfGravity 1\nSofteningGas 0.01\n",
                                                         "run.param")),
               InputError);
}

}  // namespace
}  // namespace psph::gravity
