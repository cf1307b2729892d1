#include "psph/params/param_set.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "psph/params/registry.hpp"

namespace psph::params {
namespace {

const Spec& registered(std::string_view key) {
  const Spec* spec = find_spec(key);
  if (!spec) throw std::logic_error(fmt::format("params: '{}' is not a registered parameter", key));
  return *spec;
}

}  // namespace

ParamSet::ParamSet(std::string source, std::map<std::string, Value, std::less<>> values)
    : source_(std::move(source)), values_(std::move(values)) {}

const Value& ParamSet::typed_value(std::string_view key, Type a, Type b) const {
  const Spec& spec = registered(key);
  if (spec.type != a && spec.type != b)
    throw std::logic_error(fmt::format("params: '{}' is a {}, not a {}", key, type_name(spec.type),
                                       type_name(a)));
  const auto it = values_.find(key);
  if (it == values_.end())
    throw std::logic_error(fmt::format("params: '{}' has no value (check has() first)", key));
  return it->second;
}

double ParamSet::real(std::string_view key) const {
  return std::get<double>(typed_value(key, Type::real, Type::real).typed);
}

long long ParamSet::integer(std::string_view key) const {
  return std::get<long long>(typed_value(key, Type::integer, Type::integer).typed);
}

bool ParamSet::flag(std::string_view key) const {
  return std::get<bool>(typed_value(key, Type::flag, Type::flag).typed);
}

const std::string& ParamSet::text(std::string_view key) const {
  return std::get<std::string>(typed_value(key, Type::string, Type::choice).typed);
}

std::vector<double> ParamSet::reals(std::string_view key) const {
  return std::get<std::vector<double>>(typed_value(key, Type::real_list, Type::real_list).typed);
}

bool ParamSet::has(std::string_view key) const {
  registered(key);
  return values_.contains(key);
}

bool ParamSet::given(std::string_view key) const {
  registered(key);
  const auto it = values_.find(key);
  return it != values_.end() && it->second.line > 0;
}

std::vector<std::pair<std::string, std::string>> ParamSet::used() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Spec& spec : registry()) {
    const auto it = values_.find(spec.name);
    if (it != values_.end()) out.emplace_back(spec.name, it->second.text);
  }
  return out;
}

std::string ParamSet::source() const { return source_; }

std::string ParamSet::key_location(std::string_view key) const {
  if (!given(key)) return source_;
  return fmt::format("{}:{}", source_, values_.find(key)->second.line);
}

}  // namespace psph::params
