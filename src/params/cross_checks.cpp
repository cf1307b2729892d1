#include "psph/params/cross_checks.hpp"

#include <fmt/format.h>

#include "psph/core/error.hpp"

namespace psph::params {

const std::vector<OrderRule>& order_rules() {
  static const std::vector<OrderRule> rules = {
      {"TimeMax", "TimeBegin"},
      {"MaxSizeTimestep", "MinSizeTimestep"},
  };
  return rules;
}

void check_cross_keys(const ParamSet& params) {
  for (const OrderRule& rule : order_rules()) {
    if (!params.has(rule.key) || !params.has(rule.lower)) continue;
    const double value = params.real(rule.key);
    const double lower = params.real(rule.lower);
    if (value >= lower) continue;
    const std::string where = params.key_location(rule.key);
    throw InputError(fmt::format("{}: {}: must be >= {} ({}), got {}", where, rule.key,
                                 rule.lower, lower, value));
  }
}

}  // namespace psph::params
