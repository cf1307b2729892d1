#pragma once
#include <filesystem>
#include <functional>
#include <string>

#include "psph/core/particles.hpp"
#include "psph/io/snapshot_info.hpp"

namespace psph {

// Called with the HDF5 path of each group and dataset once it is written. Tests throw from it
// to check that a failed write leaves no file at the final name.
using SnapshotWriteHook = std::function<void(const std::string& object)>;

// Writes an HDF5 snapshot in the layout info.format (docs/snapshot-format.md): GADGET flavour
// (/work/shared/formats/snapshot-readers.md, sections 1 and 3), which yt (gadget_hdf5) and pynbody
// read, or SWIFT flavour (sections 1 and 2), which yt (swift), pynbody and swiftsimio read. The
// datasets are the same (snapshot_fields.hpp); snapshot_layout.hpp holds what differs. The file
// is written to "<path>.tmp", synced and renamed to path, so a file at path is always complete.
// On failure the temporary file is removed and psph::RunError("<file>: <object>: <problem>") is
// thrown (or whatever the hook threw).
void write_snapshot(const std::filesystem::path& path, const Particles& p, const SnapshotInfo& info,
                    const SnapshotWriteHook& after_each_object = {});

}  // namespace psph
