#pragma once
// The two snapshot layouts psph writes (parameter SnapshotFormat; what each reader needs is in
// docs/snapshot-readers.md): the same datasets, named and described two ways.
#include <string>
#include <string_view>
#include <vector>

namespace psph {

enum class SnapshotFormat {
  gadget,  // GADGET flavour (its section): yt gadget_hdf5, pynbody GadgetHDFSnap
  swift,   // SWIFT flavour (its section): yt swift, pynbody SwiftSnap, swiftsimio
};

std::string_view snapshot_format_name(SnapshotFormat format);
std::vector<std::string> snapshot_format_names();  // every valid value, for the parameter registry
SnapshotFormat parse_snapshot_format(std::string_view name);  // throws std::invalid_argument

}  // namespace psph
