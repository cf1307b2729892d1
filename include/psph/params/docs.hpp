#pragma once
// Human-readable views of the registry.
#include <string>

namespace psph::params {

// The full content of docs/parameters.md (`psph --print-params-markdown`).
std::string parameters_markdown();

// Every key with its default, unit and doc as a valid parameter file (`psph --print-params`).
// Required and optional keys without a default are commented out.
std::string print_params();

}  // namespace psph::params
