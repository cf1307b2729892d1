// Names and defaults of the kernels, read from the kernel structs through dispatch_kernel().
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "psph/kernels/kernel.hpp"

namespace psph {
namespace {

constexpr std::array kAllKernelTypes{
    KernelType::cubic_spline,        KernelType::quintic_spline, KernelType::wendland_c2,
    KernelType::wendland_c4,         KernelType::wendland_c6,    KernelType::core_triangle_cubic,
    KernelType::core_triangle_quartic,
};

}  // namespace

std::string_view kernel_name(KernelType type) {
  return dispatch_kernel(type, []<class K>(K) { return std::string_view(K::name); });
}

double kernel_default_num_ngb(KernelType type) {
  return dispatch_kernel(type, []<class K>(K) { return K::default_num_ngb; });
}

std::vector<std::string> kernel_names() {
  std::vector<std::string> names;
  names.reserve(kAllKernelTypes.size());
  for (KernelType type : kAllKernelTypes) names.emplace_back(kernel_name(type));
  return names;
}

KernelType parse_kernel_type(std::string_view name) {
  for (KernelType type : kAllKernelTypes)
    if (kernel_name(type) == name) return type;
  throw std::invalid_argument(fmt::format("unknown kernel '{}' (valid: {})", name,
                                          fmt::join(kernel_names(), ", ")));
}

}  // namespace psph
