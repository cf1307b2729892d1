#pragma once
// Spline-softened point-mass interaction: the potential and force of a unit mass whose density is
// the cubic spline kernel of support h (Springel, Yoshida & White 2001, New Astron. 6, 79, eqs.
// 71-72; the softening of GADGET-2, Springel 2005, MNRAS 364, 1105, sec. 2.1). Beyond r = h it is
// exactly Newtonian; h = 2.8 eps gives the central potential -G m / eps of a Plummer sphere of
// softening eps (the "Plummer-equivalent" softening).
#include <cmath>

namespace psph::gravity {

// Support radius of the spline kernel for a Plummer-equivalent softening length eps.
inline constexpr double spline_support_per_plummer_eps = 2.8;

// Dimensionless potential W2(u), phi = G m W2(r / h) / h (Springel et al. 2001, eq. 71).
inline double spline_potential_kernel(double u) {
  if (u < 0.5) return u * u * (16.0 / 3.0 + u * u * (-48.0 / 5.0 + 32.0 / 5.0 * u)) - 14.0 / 5.0;
  if (u < 1.0)
    return 1.0 / (15.0 * u) +
           u * u * (32.0 / 3.0 + u * (-16.0 + u * (48.0 / 5.0 - 32.0 / 15.0 * u))) - 16.0 / 5.0;
  return -1.0 / u;
}

// Dimensionless force g(u), a = -G m g(r / h) r_vec / h^3, i.e. g = W2'(u) / u (eq. 72).
inline double spline_force_kernel(double u) {
  if (u < 0.5) return 32.0 / 3.0 + u * u * (-192.0 / 5.0 + 32.0 * u);
  if (u < 1.0)
    return 64.0 / 3.0 + u * (-48.0 + u * (192.0 / 5.0 - 32.0 / 3.0 * u)) -
           1.0 / (15.0 * u * u * u);
  return 1.0 / (u * u * u);
}

// Acceleration factor and potential of a source of mass m (times G) at squared distance r2 with
// spline support h: a = -factor * (x - x_source), phi = potential.
struct PairTerm {
  double factor;
  double potential;
};

// Softened particle-particle interaction (Springel et al. 2001, eqs. 71-72); h > 0.
inline PairTerm softened_pair(double gm, double r2, double h) {
  const double r = std::sqrt(r2);
  if (r >= h) return {gm / (r2 * r), -gm / r};
  const double inv_h = 1.0 / h;
  const double u = r * inv_h;
  return {gm * inv_h * inv_h * inv_h * spline_force_kernel(u),
          gm * inv_h * spline_potential_kernel(u)};
}

}  // namespace psph::gravity
