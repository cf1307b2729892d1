#pragma once
// One entry of the parameter registry: everything known about a key before any file is read.
#include <optional>
#include <string>
#include <vector>

namespace psph::params {

enum class Type {
  integer,    // a whole number, e.g. 64
  real,       // a finite floating-point number, e.g. 1e-6
  string,     // one whitespace-free token, e.g. a path
  flag,       // 0 or 1
  choice,     // one of Spec::choices
  real_list,  // 1 or 3 finite reals (one per axis, or one for all three)
};

// Whether a key must be given, and what applies when it is not.
struct Presence {
  enum class Kind { defaulted, required, optional };
  Kind kind;
  std::string text;  // defaulted: the default value as written in a file; optional: what applies
};

inline Presence default_value(std::string text) {
  return {Presence::Kind::defaulted, std::move(text)};
}
inline Presence required() { return {Presence::Kind::required, {}}; }
inline Presence optional(std::string when_absent) {
  return {Presence::Kind::optional, std::move(when_absent)};
}

// One side of an allowed range of numeric values (each value of a list is checked).
struct Bound {
  double value;
  bool inclusive;
};

inline Bound at_least(double v) { return {v, true}; }
inline Bound above(double v) { return {v, false}; }
inline Bound at_most(double v) { return {v, true}; }
inline Bound below(double v) { return {v, false}; }

struct Spec {
  std::string name;
  Type type;
  std::string unit;  // e.g. "internal length", "cm"; "" for dimensionless, non-numeric or flags
  Presence presence;
  std::optional<Bound> min{};
  std::optional<Bound> max{};
  std::vector<std::string> choices{};  // the allowed values of a Type::choice key
  std::string doc{};                   // one line
};

const char* type_name(Type type);        // "integer", "real", ... as shown in docs
std::string describe_range(const Spec& spec);  // "(0, 1]", "> 0", ... ; "" if unbounded

}  // namespace psph::params
