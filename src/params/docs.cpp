#include "psph/params/docs.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "psph/params/cross_checks.hpp"
#include "psph/params/registry.hpp"

namespace psph::params {
namespace {

// The unit as shown: numeric keys without one are dimensionless; others have none.
std::string shown_unit(const Spec& spec) {
  const bool numeric = spec.type == Type::integer || spec.type == Type::real ||
                       spec.type == Type::real_list;
  return spec.unit.empty() && numeric ? "dimensionless" : spec.unit;
}

std::string markdown_default(const Presence& p) {
  switch (p.kind) {
    case Presence::Kind::defaulted: return fmt::format("`{}`", p.text);
    case Presence::Kind::required: return "**required**";
    case Presence::Kind::optional: return fmt::format("*optional*: {}", p.text);
  }
  return "";
}

std::string markdown_allowed(const Spec& spec) {
  if (spec.type == Type::choice) return fmt::format("`{}`", fmt::join(spec.choices, "`, `"));
  if (spec.type == Type::flag) return "0, 1";
  if (spec.type == Type::real_list)
    return fmt::format("1 or 3 values, each {}", describe_range(spec));
  return describe_range(spec);
}

std::string markdown_row(const Spec& spec) {
  return fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", spec.name, type_name(spec.type),
                     markdown_default(spec.presence), shown_unit(spec), markdown_allowed(spec),
                     spec.doc);
}

std::string markdown_cross_checks() {
  std::string out = "\nChecks across keys, reported at the line of the first key:\n\n";
  for (const OrderRule& rule : order_rules())
    out += fmt::format("- `{}` >= `{}` (when both have a value)\n", rule.key, rule.lower);
  return out;
}

// The bracketed summary of a key in --print-params: type, unit, range or choices, presence.
std::string param_file_summary(const Spec& spec) {
  std::string out = type_name(spec.type);
  if (!shown_unit(spec).empty()) out += fmt::format("; unit: {}", shown_unit(spec));
  if (spec.type == Type::choice) out += fmt::format("; one of: {}", fmt::join(spec.choices, ", "));
  else if (spec.type == Type::flag) out += "; 0 or 1";
  else if (!describe_range(spec).empty()) out += fmt::format("; range: {}", describe_range(spec));
  if (spec.presence.kind == Presence::Kind::required) out += "; REQUIRED";
  if (spec.presence.kind == Presence::Kind::optional)
    out += fmt::format("; optional, default: {}", spec.presence.text);
  return out;
}

std::string param_file_entry(const Spec& spec) {
  std::string out = fmt::format("% {} [{}]\n", spec.doc, param_file_summary(spec));
  if (spec.presence.kind == Presence::Kind::defaulted)
    return out + fmt::format("{:<26}{}\n", spec.name, spec.presence.text);
  const char* placeholder = spec.type == Type::real_list ? "1 or 3 reals" : type_name(spec.type);
  return out + fmt::format("%{:<25}<{}>\n", spec.name, placeholder);
}

}  // namespace

std::string parameters_markdown() {
  std::string out =
      "# Run-time parameters\n\n"
      "<!-- Generated from src/params/registry.cpp: do not edit. Regenerate with\n"
      "     build/psph --print-params-markdown > docs/parameters.md -->\n\n"
      "A parameter file has one `Key value` per line (a list key takes its values separated by\n"
      "whitespace); `%` starts a comment that runs to the end of the line; blank lines are\n"
      "ignored. Keys are case-sensitive and each may be given once. An unknown, duplicated,\n"
      "missing or ill-typed key, or a value out of range, stops psph before any output with exit\n"
      "status 2 and a one-line message `<file>:<line>: <Key>: <what is wrong>`.\n"
      "`psph --print-params` prints a parameter file with every key at its default.\n\n"
      "| Key | Type | Default | Unit | Allowed | Meaning |\n"
      "|---|---|---|---|---|---|\n";
  for (const Spec& spec : registry()) out += markdown_row(spec);
  return out + markdown_cross_checks();
}

std::string print_params() {
  std::string out =
      "% psph parameter file with every key at its default (psph --print-params).\n"
      "% One \"Key value\" per line; '%' starts a comment. Keys that are required, or whose\n"
      "% default comes from elsewhere, are commented out: remove the '%' and give a value.\n";
  for (const Spec& spec : registry()) {
    out += '\n';
    out += param_file_entry(spec);
  }
  return out;
}

}  // namespace psph::params
