#include "psph/io/snapshot_format.hpp"

#include <array>
#include <stdexcept>

namespace psph {

namespace {
constexpr std::array all_formats{SnapshotFormat::gadget, SnapshotFormat::swift};
}  // namespace

std::string_view snapshot_format_name(SnapshotFormat format) {
  return format == SnapshotFormat::swift ? "swift" : "gadget";
}

std::vector<std::string> snapshot_format_names() {
  std::vector<std::string> names;
  for (const SnapshotFormat format : all_formats) names.emplace_back(snapshot_format_name(format));
  return names;
}

SnapshotFormat parse_snapshot_format(std::string_view name) {
  for (const SnapshotFormat format : all_formats)
    if (snapshot_format_name(format) == name) return format;
  throw std::invalid_argument("unknown snapshot format '" + std::string(name) +
                              "' (valid: gadget, swift)");
}

}  // namespace psph
