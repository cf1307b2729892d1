#include "psph/io/snapshot_layout.hpp"

#include <array>

#include "psph/io/dataset_units.hpp"
#include "psph/io/snapshot_groups.hpp"
#include "psph/io/swift_groups.hpp"

namespace psph {

namespace {

using Info = SnapshotInfo;
using Loc = h5::Location;

// Adaptors from each fill function's own arguments to SnapshotGroup::fill.
template <void (*F)(const Loc&, const Info&)>
void with_info(const Loc& group, const FileCounts&, const Info& info) { F(group, info); }
template <void (*F)(const Loc&, const Units&)>
void with_units(const Loc& group, const FileCounts&, const Info& info) { F(group, info.units); }
template <void (*F)(const Loc&)>
void alone(const Loc& group, const FileCounts&, const Info&) { F(group); }
void left_empty(const Loc&, const FileCounts&, const Info&) {}

// GADGET flavour (docs/snapshot-readers.md). No Code attribute and no Config, Constants,
// FOF, Group or Subhalo group: they make yt take the file for SWIFT, AREPO, OWLS or a catalogue.
constexpr std::array gadget_groups{
    SnapshotGroup{"Header", fill_gadget_header},
    SnapshotGroup{"Units", with_units<fill_gadget_units>},
    SnapshotGroup{"Parameters", with_info<fill_gadget_parameters>},
    SnapshotGroup{"HydroScheme", with_info<fill_hydro_scheme>},
};

// SWIFT flavour (its section there). yt needs HydroScheme and SubgridScheme to exist (both may be empty);
// pynbody reads InternalCodeUnits, yt and swiftsimio read Units.
constexpr std::array swift_groups{
    SnapshotGroup{"Header", fill_swift_header},
    SnapshotGroup{"Units", with_units<fill_swift_units>},
    SnapshotGroup{"InternalCodeUnits", with_units<fill_swift_units>},
    SnapshotGroup{"Policy", alone<fill_swift_policy>},
    SnapshotGroup{"Cosmology", alone<fill_swift_cosmology>},
    SnapshotGroup{"Parameters", with_info<fill_swift_parameters>},
    SnapshotGroup{"HydroScheme", with_info<fill_hydro_scheme>},
    SnapshotGroup{"SubgridScheme", left_empty},
    SnapshotGroup{"Code", alone<fill_swift_code>},
};

constexpr SnapshotLayout gadget_layout{gadget_groups, write_gadget_dataset_units};
constexpr SnapshotLayout swift_layout{swift_groups, write_swift_dataset_units};

}  // namespace

const SnapshotLayout& snapshot_layout(SnapshotFormat format) {
  return format == SnapshotFormat::swift ? swift_layout : gadget_layout;
}

}  // namespace psph
