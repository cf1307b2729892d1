#include "psph/params/spec.hpp"

#include <fmt/format.h>

namespace psph::params {

const char* type_name(Type type) {
  switch (type) {
    case Type::integer: return "integer";
    case Type::real: return "real";
    case Type::string: return "string";
    case Type::flag: return "flag";
    case Type::choice: return "choice";
    case Type::real_list: return "real list";
  }
  return "?";
}

std::string describe_range(const Spec& spec) {
  const auto& lo = spec.min;
  const auto& hi = spec.max;
  if (lo && hi)
    return fmt::format("{}{}, {}{}", lo->inclusive ? '[' : '(', lo->value, hi->value,
                       hi->inclusive ? ']' : ')');
  if (lo) return fmt::format("{} {}", lo->inclusive ? ">=" : ">", lo->value);
  if (hi) return fmt::format("{} {}", hi->inclusive ? "<=" : "<", hi->value);
  return "";
}

}  // namespace psph::params
