// The spline-softened pair interaction against the field of the cubic-spline density it stands
// for, its Newtonian limit and its Plummer equivalence; G in internal units.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "psph/core/constants.hpp"
#include "psph/core/units.hpp"
#include "psph/gravity/gravitational_constant.hpp"
#include "psph/gravity/softened_pair.hpp"
#include "psph/gravity/softening.hpp"
#include "psph/kernels/cubic_spline.hpp"

namespace psph::gravity {
namespace {

// Mass of a unit-mass cubic spline of support h inside radius r: 4 pi int_0^r W(s/h)/h^3 s^2 ds,
// by composite Simpson on [0, r] split at the kernel's knot (the integrand is a polynomial of
// degree 5 on each piece, so 2000 Simpson panels leave an error ~1e-14 relative).
double enclosed_mass(double r, double h) {
  auto integrate = [h](double a, double b) {
    constexpr int panels = 2000;
    const double dx = (b - a) / panels;
    auto f = [h](double s) { return s * s * CubicSpline::w(s / h) / (h * h * h); };
    double sum = f(a) + f(b);
    for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * dx);
    return sum * dx / 3.0;
  };
  const double knot = 0.5 * h;
  const double inner = integrate(0.0, std::min(r, knot));
  const double outer = r > knot ? integrate(knot, std::min(r, h)) : 0.0;
  return 4.0 * constants::pi * (inner + outer);
}

TEST(GravityPair, ForceIsThatOfTheSplineDensityByGaussLaw) {
  const double gm = 2.5, h = 0.7;
  for (double u = 0.02; u < 1.3; u += 0.02) {
    const double r = u * h;
    const PairTerm p = softened_pair(gm, r * r, h);
    const double expected = gm * enclosed_mass(r, h) / (r * r);  // |a| = G M(<r) / r^2
    // Quadrature error ~1e-14 (above); the closed form has a few ulp of cancellation.
    EXPECT_NEAR(p.factor * r, expected, 1e-11 * expected) << "u = " << u;
  }
}

TEST(GravityPair, PotentialIsMinusTheIntegralOfTheForce) {
  const double gm = 1.3, h = 0.4;
  for (double u = 0.05; u < 1.2; u += 0.05) {
    // Central difference: error (dr^2 / 6) phi''' ~ 1e-10 relative for dr = 1e-5 h; roundoff
    // eps |phi| / dr ~ 1e-11.
    const double r = u * h, dr = 1e-5 * h;
    const double dphi = (softened_pair(gm, (r + dr) * (r + dr), h).potential -
                         softened_pair(gm, (r - dr) * (r - dr), h).potential) / (2.0 * dr);
    const double acc = softened_pair(gm, r * r, h).factor * r;
    EXPECT_NEAR(dphi, acc, 1e-8 * acc) << "u = " << u;
  }
}

TEST(GravityPair, ExactlyNewtonianBeyondTheSupport) {
  const double gm = 3.0, eps = 0.1, h = spline_support_per_plummer_eps * eps;
  for (double r : {h, 1.0001 * h, 2.0 * h, 100.0 * h}) {
    const PairTerm p = softened_pair(gm, r * r, h);
    EXPECT_DOUBLE_EQ(p.factor, gm / (r * r * r));
    EXPECT_DOUBLE_EQ(p.potential, -gm / r);
  }
  // Continuity at the knot u = 1/2 and at u = 1 (the piecewise forms join to roundoff).
  for (double u : {0.5, 1.0}) {
    EXPECT_NEAR(spline_force_kernel(u * (1 - 1e-12)), spline_force_kernel(u * (1 + 1e-12)), 1e-9);
    EXPECT_NEAR(spline_potential_kernel(u * (1 - 1e-12)), spline_potential_kernel(u * (1 + 1e-12)),
                1e-9);
  }
}

TEST(GravityPair, CentralPotentialIsPlummerEquivalent) {
  // phi(0) = -G m / eps for h = 2.8 eps, the central potential of a Plummer sphere (eq. 71 with
  // W2(0) = -14/5).
  const double gm = 1.7, eps = 0.03;
  const PairTerm p = softened_pair(gm, 0.0, spline_support_per_plummer_eps * eps);
  EXPECT_NEAR(p.potential, -gm / eps, 1e-14 * gm / eps);
}

TEST(GravitySoftening, SupportsFollowTheTypeTable) {
  const SofteningTable eps{0.1, 0.2, 0.0, 0.0, 0.4, 0.0};
  const std::vector<std::uint8_t> types{0, 1, 4, 1};
  const std::vector<double> h = spline_supports(types, eps);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_DOUBLE_EQ(h[0], 2.8 * 0.1);
  EXPECT_DOUBLE_EQ(h[1], 2.8 * 0.2);
  EXPECT_DOUBLE_EQ(h[2], 2.8 * 0.4);
  // A type without a softening length, or outside 0..5, is an error naming the particle.
  const std::vector<std::uint8_t> unsoftened{0, 2};
  EXPECT_THROW(spline_supports(unsoftened, eps), std::invalid_argument);
  const std::vector<std::uint8_t> bad{6};
  EXPECT_THROW(spline_supports(bad, eps), std::invalid_argument);
}

TEST(GravityUnits, GInKpcSolarMassKmPerSecond) {
  // G_cgs M_unit / (L_unit V_unit^2) with CODATA 2018 G, psph's solar mass (constants.hpp), the
  // IAU parsec and km/s, written out: the same arithmetic to a few ulp.
  const double expected = 6.67430e-8 * 1.98841586e43 / (3.0856775814913673e21 * 1e10);
  EXPECT_NEAR(gravitational_constant(default_units()), expected, 1e-13 * expected);
  // The value GADGET users know, G = 4.3009e-6 kpc (km/s)^2 / Msun, to its 5 digits.
  EXPECT_NEAR(gravitational_constant(default_units()), 4.3009e4, 1e-4 * 4.3009e4);
}

}  // namespace
}  // namespace psph::gravity
