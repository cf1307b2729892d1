#pragma once
#include <stdexcept>
#include <string>

namespace psph {

// Bad user input (parameter file, IC file, command line). main() prints what() as one line and
// exits with status 2 before any output is written. The message names file, line and key.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that cannot go on (h fails to converge, NaN, timestep underflow). main() prints what()
// as one line and exits with status 3. The message names step, particle ID and field.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace psph
