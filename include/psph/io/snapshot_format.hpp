#pragma once
// The two snapshot layouts psph writes (parameter SnapshotFormat; what each reader needs is in
// docs/snapshot-readers.md): the same datasets, named and described two ways.
#include "psph/core/named_choice.hpp"

namespace psph {

enum class SnapshotFormat {
  gadget,  // GADGET flavour (its section): yt gadget_hdf5, pynbody GadgetHDFSnap
  swift,   // SWIFT flavour (its section): yt swift, pynbody SwiftSnap, swiftsimio
};
inline constexpr ChoiceTable<SnapshotFormat, 2> snapshot_format_choices{{
    {"gadget", SnapshotFormat::gadget},
    {"swift", SnapshotFormat::swift},
}};

}  // namespace psph
