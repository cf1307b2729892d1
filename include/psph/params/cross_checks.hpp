#pragma once
// Checks that involve more than one key, run after every key has been read and validated.
#include <string>
#include <vector>

#include "psph/params/param_set.hpp"

namespace psph::params {

// value(key) >= value(lower) for two real keys, checked whenever both have a value;
// a violation is reported at key's location.
struct OrderRule {
  std::string key;
  std::string lower;
};

const std::vector<OrderRule>& order_rules();

// Throws psph::InputError "<file>:<line>: <key>: must be >= <lower> (<value>), got <value>".
void check_cross_keys(const ParamSet& params);

}  // namespace psph::params
