#pragma once
// SPH kernels in 3D with compact support radius h (GADGET convention: W = 0 for r >= h).
//
// A kernel type K is a stateless struct with
//   static constexpr const char* name;        // the KernelType parameter value
//   static constexpr double default_num_ngb;  // DesNumNgb when the parameter file omits it
//   static double w(double q);                // dimensionless shape, q = r/h in [0, 1]
//   static double dw_dq(double q);            // its derivative
//   static constexpr std::array<double, n> knots;  // interior break points of the pieces,
//                                                   // ascending (for quadrature and tests)
// normalised so that W(r, h) = w(r/h) / h^3 integrates to 1 over the ball of radius h.
// The engine never names a kernel: it calls dispatch_kernel() once, outside the loops.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "psph/kernels/cubic_spline.hpp"

namespace psph {

enum class KernelType {
  cubic_spline,
  quintic_spline,
  wendland_c2,
  wendland_c4,
  wendland_c6,
  core_triangle_cubic,
  core_triangle_quartic,
};

// W(r, h) and dW/dr for kernel K, given 1/h.
template <class K>
inline double kernel_w(double r, double h_inv) {
  const double q = r * h_inv;
  return q < 1.0 ? K::w(q) * h_inv * h_inv * h_inv : 0.0;
}
template <class K>
inline double kernel_dw_dr(double r, double h_inv) {
  const double q = r * h_inv;
  return q < 1.0 ? K::dw_dq(q) * h_inv * h_inv * h_inv * h_inv : 0.0;
}

KernelType parse_kernel_type(std::string_view name);  // throws std::invalid_argument
std::string_view kernel_name(KernelType type);
double kernel_default_num_ngb(KernelType type);
std::vector<std::string> kernel_names();  // every valid KernelType value, for the parameter registry

// Calls f(K{}) with the kernel struct named by type: the one run-time switch over kernels.
template <class F>
decltype(auto) dispatch_kernel(KernelType type, F&& f);

}  // namespace psph

#include "psph/kernels/kernel_dispatch.hpp"
