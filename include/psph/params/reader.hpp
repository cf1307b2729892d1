#pragma once
// GADGET-style parameter files: one "Key value..." per line, '%' starts a comment to end of line.
// Every key is checked against the registry; any problem throws psph::InputError whose what()
// is one line "<file>:<line>: <Key>: <what is wrong>".
#include <string>
#include <string_view>

#include "psph/params/param_set.hpp"

namespace psph::params {

ParamSet read_param_file(const std::string& path);
ParamSet parse_params(std::string_view text, const std::string& name);  // name: used in messages

}  // namespace psph::params
