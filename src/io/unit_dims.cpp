#include "psph/io/unit_dims.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace psph {

namespace {

// Integers exactly; other powers in the shortest form that reads back as the same double.
std::string format_power(double power) {
  if (std::abs(power - std::round(power)) < 1e-12)
    return std::to_string(static_cast<long>(std::round(power)));
  std::array<char, 32> buf{};
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), power).ptr;
  return std::string(buf.data(), end);
}

// " name^power" ("name" alone for power 1, nothing for power 0).
std::string power_term(const char* name, double power) {
  if (std::abs(power) < 1e-12) return "";
  if (std::abs(power - 1.0) < 1e-12) return std::string(" ") + name;
  return std::string(" ") + name + "^" + format_power(power);
}

}  // namespace

double cgs_conversion_factor(const UnitDims& dims, const Units& units) {
  return std::pow(units.mass_g, dims.mass) * std::pow(units.length_cm, dims.length) *
         std::pow(units.time_s(), dims.time);
}

std::string unit_description(const UnitDims& dims) {
  const std::string code = power_term("U_M", dims.mass) + power_term("U_L", dims.length) +
                           power_term("U_T", dims.time);
  const std::string cgs = power_term("g", dims.mass) + power_term("cm", dims.length) +
                          power_term("s", dims.time);
  if (code.empty()) return "[1]";
  return code.substr(1) + " [" + cgs.substr(1) + "]";
}

}  // namespace psph
