// libFuzzer target: psph::params::parse_params on arbitrary bytes.
// Properties checked for every input (any violation aborts, which libFuzzer reports):
//  - the only exception is psph::InputError, whose message is one line starting with the name
//    of the file ("fuzz.param");
//  - an accepted file echoed as "Key value" lines (what snapshots store as their Parameters)
//    parses again to the same keys and values.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "psph/core/error.hpp"
#include "psph/params/param_set.hpp"
#include "psph/params/reader.hpp"

namespace {

[[noreturn]] void violated(const char* property, const std::string& detail) {
  std::fprintf(stderr, "fuzz_params: %s: %s\n", property, detail.c_str());
  std::abort();
}

void check_rejection(const psph::InputError& e, const std::string& name) {
  const std::string_view msg = e.what();
  if (msg.find('\n') != std::string_view::npos) violated("message is not one line", e.what());
  if (!msg.starts_with(name + ":")) violated("message does not name the file", e.what());
}

void check_round_trip(const psph::params::ParamSet& params) {
  std::string echo;
  for (const auto& [key, text] : params.used()) echo += key + " " + text + "\n";
  try {
    if (psph::params::parse_params(echo, "echo.param").used() != params.used())
      violated("echoed parameters parse to other values", echo);
  } catch (const psph::InputError& e) {
    violated("echoed parameters are rejected", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string name = "fuzz.param";
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    check_round_trip(psph::params::parse_params(text, name));
  } catch (const psph::InputError& e) {
    check_rejection(e, name);
  }
  return 0;
}
