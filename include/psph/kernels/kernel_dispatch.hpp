#pragma once
// dispatch_kernel(), declared in kernel.hpp: the one run-time switch from KernelType to the
// kernel struct. Adding a kernel means one header, one enumerator and one case here.
#include <stdexcept>
#include <utility>

#include "psph/kernels/core_triangle_cubic.hpp"
#include "psph/kernels/core_triangle_quartic.hpp"
#include "psph/kernels/cubic_spline.hpp"
#include "psph/kernels/kernel.hpp"
#include "psph/kernels/quintic_spline.hpp"
#include "psph/kernels/wendland_c2.hpp"
#include "psph/kernels/wendland_c4.hpp"
#include "psph/kernels/wendland_c6.hpp"

namespace psph {

template <class F>
decltype(auto) dispatch_kernel(KernelType type, F&& f) {
  switch (type) {
    case KernelType::cubic_spline: return std::forward<F>(f)(CubicSpline{});
    case KernelType::quintic_spline: return std::forward<F>(f)(QuinticSpline{});
    case KernelType::wendland_c2: return std::forward<F>(f)(WendlandC2{});
    case KernelType::wendland_c4: return std::forward<F>(f)(WendlandC4{});
    case KernelType::wendland_c6: return std::forward<F>(f)(WendlandC6{});
    case KernelType::core_triangle_cubic: return std::forward<F>(f)(CoreTriangleCubic{});
    case KernelType::core_triangle_quartic: return std::forward<F>(f)(CoreTriangleQuartic{});
  }
  throw std::invalid_argument("dispatch_kernel: KernelType value out of range");
}

}  // namespace psph
