#include "psph/params/reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "psph/core/error.hpp"
#include "psph/params/cross_checks.hpp"
#include "psph/params/edit_distance.hpp"
#include "psph/params/parse_value.hpp"
#include "psph/params/registry.hpp"

namespace psph::params {
namespace {

using ValueMap = std::map<std::string, Value, std::less<>>;

// A line that is not blank once its comment is removed.
struct Line {
  int number;
  std::string key;
  std::vector<std::string> values;
};

std::vector<Line> meaningful_lines(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t newline = std::min(text.find('\n', start), text.size());
    ++number;
    std::string_view line = text.substr(start, newline - start);
    const auto words = split_words(line.substr(0, line.find('%')));  // '%' comments to end of line
    if (!words.empty()) lines.push_back({number, words[0], {words.begin() + 1, words.end()}});
    start = newline + 1;
  }
  return lines;
}

InputError error_at(const std::string& where, std::string_view key, std::string_view what) {
  return InputError(fmt::format("{}: {}: {}", where, key, what));
}

std::string unknown_key_message(std::string_view key) {
  const Spec& nearest = nearest_spec(key);
  const bool only_case = edit_distance_icase(key, nearest.name) == 0;
  return fmt::format("unknown parameter{}; did you mean '{}'?",
                     only_case ? " (keys are case-sensitive)" : "", nearest.name);
}

void add_line(ValueMap& values, const Line& line, const std::string& name) {
  const std::string where = fmt::format("{}:{}", name, line.number);
  const Spec* spec = find_spec(line.key);
  if (!spec) throw error_at(where, line.key, unknown_key_message(line.key));
  if (const auto first = values.find(line.key); first != values.end())
    throw error_at(where, line.key,
                   fmt::format("duplicate key (first given at line {})", first->second.line));
  try {
    values.emplace(spec->name, Value{parse_value(*spec, line.values),
                                     fmt::format("{}", fmt::join(line.values, " ")), line.number});
  } catch (const std::invalid_argument& e) {
    throw error_at(where, line.key, e.what());
  }
}

void add_defaults(ValueMap& values, const std::string& name) {
  for (const Spec& spec : registry()) {
    if (values.contains(spec.name)) continue;
    if (spec.presence.kind == Presence::Kind::required)
      throw error_at(name, spec.name, "required parameter is missing");
    if (spec.presence.kind == Presence::Kind::defaulted)
      values.emplace(spec.name, default_of(spec));
  }
}

}  // namespace

ParamSet parse_params(std::string_view text, const std::string& name) {
  ValueMap values;
  for (const Line& line : meaningful_lines(text)) add_line(values, line, name);
  add_defaults(values, name);
  ParamSet params(name, std::move(values));
  check_cross_keys(params);
  return params;
}

ParamSet read_param_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("{}: cannot open parameter file: it is a directory", path));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("{}: cannot open parameter file: {}", path, std::strerror(errno)));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: cannot open parameter file: read error", path));
  return parse_params(content.str(), path);
}

}  // namespace psph::params
