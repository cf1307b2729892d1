#pragma once
// Pair interactions of the force loop, as small pure functions. Conventions: dx = r_i - r_j,
// r = |dx|, dw_i = (dW/dr)(r, h_i) / r so that grad_i W_ij(h_i) = dw_i dx. Every pair term that
// enters the momentum equation is symmetric under i <-> j (written with commutative operations
// only), so that the force on i is bitwise minus the force on j: momentum is conserved to
// roundoff.
#include <algorithm>
#include <cmath>

namespace psph {

// One half of the general EOM (docs/equations.md eq. (2); Hopkins 2012 eq. 12-13):
//   x_i x_j (P_i / y_i^2) f_ij dw_i  with  f_ij = 1 - (xtilde_j / x_j) a_i,
// written as q_i (x_j - xtilde_j a_i) dw_i with q_i = x_i P_i / y_i^2.
// m_i dv_i/dt = -sum_j [half(i,j) + half(j,i)] dx, and m_i du_i/dt = sum_j half(i,j) (v_ij . dx).
inline double eom_half(double q_i, double a_i, double x_j, double xtilde_j, double dw_i) {
  return q_i * (x_j - xtilde_j * a_i) * dw_i;
}

// Morris (1996) pressure gradient m_i m_j (P_j - P_i) / (rho_i rho_j) grad W_ij, with the
// kernel gradient averaged over h_i and h_j; not antisymmetric, so momentum is not conserved.
inline double morris96_pair(double m_i, double m_j, double p_i, double p_j, double rho_i,
                            double rho_j, double dw_i, double dw_j) {
  return m_i * m_j * (p_j - p_i) / (rho_i * rho_j) * 0.5 * (dw_i + dw_j);
}

// Signal velocity v_sig = c_i + c_j - 3 w_ij with w_ij = min(v_ij . dx / r, 0)
// (Monaghan 1997; Springel 2005 eq. 14).
inline double signal_velocity(double c_i, double c_j, double w_ij) {
  return c_i + c_j - 3.0 * std::min(w_ij, 0.0);
}

// Artificial viscosity Pi_ij = -(alpha_ij / 2) v_sig w_ij / rho_ij for approaching pairs
// (w_ij < 0), else 0 (Springel 2005 eq. 14), rho_ij = (rho_i + rho_j) / 2.
inline double viscosity_pi(double alpha_ij, double v_sig, double w_ij, double rho_i, double rho_j) {
  return w_ij < 0.0 ? -alpha_ij * v_sig * w_ij / (rho_i + rho_j) : 0.0;
}

// Pair coefficient alpha_ij = (alpha_i + alpha_j)/2 * (f_i + f_j)/2 with f the Balsara (1989)
// factors (1 when the switch is off), as in GADGET-2 (Springel 2005 §2.1).
inline double viscosity_alpha_ij(double alpha_i, double alpha_j, double f_i, double f_j) {
  return 0.25 * (alpha_i + alpha_j) * (f_i + f_j);
}

// Viscous pair term m_i m_j Pi_ij (dw_i + dw_j) / 2 (Springel 2005 eq. 14 with the symmetrised
// kernel gradient): m_i dv_i/dt = -sum_j visc dx and m_i du_i/dt = sum_j (visc / 2) (v_ij . dx).
inline double viscosity_pair(double m_i, double m_j, double pi_ij, double dw_i, double dw_j) {
  return m_i * m_j * pi_ij * 0.5 * (dw_i + dw_j);
}

// Artificial thermal conductivity of Price (2008, J. Comput. Phys. 227, 10040; its conduction
// term and signal velocity v_sig^u: equation numbers not checked against the paper):
//   m_i du_i/dt = m_i m_j alpha_u v_u (u_i - u_j) / rho_ij * (dW/dr)_ij
// with v_u = sqrt(|P_i - P_j| / rho_ij), rho_ij = (rho_i + rho_j) / 2 and (dW/dr)_ij the mean
// over h_i and h_j (dw r). (dW/dr) < 0: heat flows from the hotter particle. Everything but
// (u_i - u_j) is symmetric under i <-> j, so the j term is bitwise minus this one and the pair
// exchanges thermal energy without creating any.
inline double conduction_pair(double m_i, double m_j, double alpha_u, double p_i, double p_j,
                              double rho_i, double rho_j, double u_i, double u_j, double dw_i,
                              double dw_j, double r) {
  const double rho_ij = 0.5 * (rho_i + rho_j);
  const double v_u = std::sqrt(std::abs(p_i - p_j) / rho_ij);
  return m_i * m_j * alpha_u * v_u / rho_ij * (0.5 * (dw_i + dw_j) * r) * (u_i - u_j);
}

// Balsara (1989) shear limiter f = |div v| / (|div v| + |curl v| + 1e-4 c / h).
inline double balsara_factor(double div_v, double curl_v, double c, double h) {
  const double d = std::abs(div_v);
  const double denom = d + curl_v + 1e-4 * c / h;
  return denom > 0.0 ? d / denom : 0.0;
}

}  // namespace psph
