#pragma once
// The validated contents of a parameter file, with the registry's defaults filled in.
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "psph/core/named_choice.hpp"
#include "psph/params/spec.hpp"

namespace psph::params {

// A value of one key in the C++ type of its Spec::type
// (integer: long long; real: double; flag: bool; string and choice: std::string; real_list).
using TypedValue = std::variant<long long, double, bool, std::string, std::vector<double>>;

struct Value {
  TypedValue typed;
  std::string text;  // as written in the file (tokens joined by one space), or the default
  int line;          // line in the file; 0 when the value is the registry's default
};

class ParamSet {
 public:
  // Built by parse_params() / read_param_file(), which validate every value first.
  ParamSet(std::string source, std::map<std::string, Value, std::less<>> values);

  // Typed getters. They throw std::logic_error (a bug in the caller, not bad input) if the key
  // is not in the registry, is of another type, or has no value (optional key not given:
  // check has() first).
  double real(std::string_view key) const;
  long long integer(std::string_view key) const;
  bool flag(std::string_view key) const;
  const std::string& text(std::string_view key) const;    // string and choice keys
  std::vector<double> reals(std::string_view key) const;  // real_list keys (1 or 3 values)
  // A choice key's value as the enum of the table its registry choices were listed from.
  template <class E, std::size_t N>
  E choice(std::string_view key, const ChoiceTable<E, N>& table) const {
    return parse_choice(table, text(key), key);
  }

  bool has(std::string_view key) const;    // given in the file or has a default
  bool given(std::string_view key) const;  // written in the file

  // Every key with a value, in registry order, as (key, text): for echoing into snapshots.
  std::vector<std::pair<std::string, std::string>> used() const;

  std::string source() const;  // the file name as given to the reader
  // "file:line" of a key written in the file; just "file" for a default or absent key, so that
  // "<key_location>: <Key>: <what is wrong>" is the message format for later cross-checks.
  std::string key_location(std::string_view key) const;

 private:
  const Value& typed_value(std::string_view key, Type a, Type b) const;

  std::string source_;
  std::map<std::string, Value, std::less<>> values_;
};

}  // namespace psph::params
