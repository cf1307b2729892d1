#include "psph/params/parse_value.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace psph::params {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

std::string expected(const Spec& spec) {
  switch (spec.type) {
    case Type::integer: return "an integer";
    case Type::real: return "a real number";
    case Type::string: return "a string";
    case Type::flag: return "a flag (0 or 1)";
    case Type::choice: return fmt::format("one of: {}", fmt::join(spec.choices, ", "));
    case Type::real_list: return "1 or 3 real numbers";
  }
  return "?";
}

// What one token of spec's value must be.
std::string expected_token(const Spec& spec) {
  return spec.type == Type::real_list ? "a real number" : expected(spec);
}

// from_chars does not take a leading '+', which C's atof (and so GADGET) accepts.
std::string_view without_plus(std::string_view s) {
  return s.size() > 1 && s[0] == '+' && s[1] != '+' && s[1] != '-' ? s.substr(1) : s;
}

template <class T>
T to_number(const Spec& spec, const std::string& token) {
  const std::string_view s = without_plus(token);
  T value{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range)
    fail(fmt::format("'{}' is out of the range of a 64-bit {}", token,
                     std::is_floating_point_v<T> ? "double" : "integer"));
  if (ec != std::errc{} || end != s.data() + s.size())
    fail(fmt::format("expected {}, got '{}'", expected_token(spec), token));
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) fail(fmt::format("expected a finite real number, got '{}'", token));
  }
  return value;
}

void check_range(const Spec& spec, double value, const std::string& token) {
  const bool too_low = spec.min && (value < spec.min->value ||
                                    (!spec.min->inclusive && value == spec.min->value));
  const bool too_high = spec.max && (value > spec.max->value ||
                                     (!spec.max->inclusive && value == spec.max->value));
  if (!too_low && !too_high) return;
  const bool interval = spec.min && spec.max;
  fail(fmt::format("value '{}' is out of range: must be {}{}", token, interval ? "in " : "",
                   describe_range(spec)));
}

void check_count(const Spec& spec, std::size_t n) {
  if (n == 0) fail(fmt::format("missing value: expected {}", expected(spec)));
  if (spec.type == Type::real_list && n != 1 && n != 3)
    fail(fmt::format("expected 1 or 3 values, got {}", n));
  if (spec.type != Type::real_list && n != 1) fail(fmt::format("expected 1 value, got {}", n));
}

TypedValue parse_scalar(const Spec& spec, const std::string& token) {
  switch (spec.type) {
    case Type::integer: {
      const auto v = to_number<long long>(spec, token);
      check_range(spec, static_cast<double>(v), token);
      return v;
    }
    case Type::real: {
      const auto v = to_number<double>(spec, token);
      check_range(spec, v, token);
      return v;
    }
    case Type::flag:
      if (token != "0" && token != "1")
        fail(fmt::format("expected {}, got '{}'", expected(spec), token));
      return token == "1";
    case Type::choice:
      if (std::find(spec.choices.begin(), spec.choices.end(), token) == spec.choices.end())
        fail(fmt::format("bad choice '{}': expected {}", token, expected(spec)));
      return token;
    case Type::string: return token;
    case Type::real_list: break;  // not a scalar: parse_value() handles it
  }
  throw std::logic_error("params: parse_scalar called for a list");
}

}  // namespace

std::vector<std::string> split_words(std::string_view text) {
  std::vector<std::string> words;
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  auto it = text.begin();
  while (true) {
    it = std::find_if_not(it, text.end(), is_space);
    if (it == text.end()) return words;
    const auto end = std::find_if(it, text.end(), is_space);
    words.emplace_back(it, end);
    it = end;
  }
}

TypedValue parse_value(const Spec& spec, std::span<const std::string> tokens) {
  check_count(spec, tokens.size());
  if (spec.type != Type::real_list) return parse_scalar(spec, tokens[0]);
  std::vector<double> values;
  for (const auto& token : tokens) {
    values.push_back(to_number<double>(spec, token));
    check_range(spec, values.back(), token);
  }
  return values;
}

Value default_of(const Spec& spec) {
  if (spec.presence.kind != Presence::Kind::defaulted)
    throw std::logic_error(fmt::format("params: {} has no default", spec.name));
  const auto words = split_words(spec.presence.text);
  try {
    return Value{parse_value(spec, words), fmt::format("{}", fmt::join(words, " ")), 0};
  } catch (const std::invalid_argument& e) {
    throw std::logic_error(fmt::format("params: registry default of {}: {}", spec.name, e.what()));
  }
}

}  // namespace psph::params
