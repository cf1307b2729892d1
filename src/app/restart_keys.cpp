#include "psph/app/restart_keys.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <map>

#include "psph/core/error.hpp"
#include "psph/params/registry.hpp"

namespace psph {

namespace {

bool changeable(std::string_view key) {
  const auto& keys = restart_changeable_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// The value of spec's key in canonical text (the key has a value).
std::string canonical_value(const params::ParamSet& params, const params::Spec& spec) {
  switch (spec.type) {
    case params::Type::integer:
      return fmt::format("{}", params.integer(spec.name));
    case params::Type::real:
      return fmt::format("{}", params.real(spec.name));
    case params::Type::flag:
      return params.flag(spec.name) ? "1" : "0";
    case params::Type::real_list: {  // one value stands for all three axes
      std::vector<double> v = params.reals(spec.name);
      if (v.size() == 1) v.assign(3, v[0]);
      return fmt::format("{}", fmt::join(v, " "));
    }
    case params::Type::string:
    case params::Type::choice:
      break;
  }
  return params.text(spec.name);
}

// Key -> value of a physics_keys_text.
std::map<std::string, std::string, std::less<>> parse_keys(std::string_view text) {
  std::map<std::string, std::string, std::less<>> keys;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    const std::string_view line = text.substr(0, end);
    const std::size_t space = std::min(line.find(' '), line.size());
    keys.emplace(line.substr(0, space), line.substr(std::min(space + 1, line.size())));
    text.remove_prefix(std::min(end + 1, text.size()));
  }
  return keys;
}

}  // namespace

const std::vector<std::string_view>& restart_changeable_keys() {
  static const std::vector<std::string_view> keys{
      "InitCondFile", "OutputDir", "SnapshotFileBase", "SnapshotFormat", "NumFilesPerSnapshot",
      "OutputAccelerations", "PowerSpectrumGrid", "TimeMax", "TimeBetSnapshot", "CpuTimeBetRestartFile",
      "RestartEveryNSteps"};
  return keys;
}

std::string physics_keys_text(const params::ParamSet& params) {
  std::string text;
  for (const params::Spec& spec : params::registry())
    if (!changeable(spec.name) && params.has(spec.name))
      text += fmt::format("{} {}\n", spec.name, canonical_value(params, spec));
  return text;
}

std::string keys_checksum(std::string_view text) {
  // FNV-1a, 64-bit (Fowler, Noll and Vo; offset basis and prime of the published definition).
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ull;
  return fmt::format("{:016x}", hash);
}

void check_physics_keys(const params::ParamSet& params, std::string_view saved,
                        const std::string& set) {
  const auto then = parse_keys(saved);
  const auto now = parse_keys(physics_keys_text(params));
  for (const params::Spec& spec : params::registry()) {
    const auto a = now.find(spec.name), b = then.find(spec.name);
    const std::string here = a == now.end() ? "not set" : a->second;
    const std::string there = b == then.end() ? "not set" : b->second;
    if (here == there) continue;
    throw InputError(fmt::format(
        "{}: {}: {} here, but {} in the restart set {}; a restart may change only {}",
        params.key_location(spec.name), spec.name, here, there, set,
        fmt::join(restart_changeable_keys(), ", ")));
  }
  for (const auto& [key, value] : then)
    if (!now.contains(key))
      throw InputError(fmt::format("{}: restart set has the unknown key {} ({})", set, key, value));
}

}  // namespace psph
