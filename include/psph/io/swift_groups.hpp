#pragma once
// The attributes of the groups besides PartType0 in the SWIFT layout (its section in
// docs/snapshot-readers.md), read by yt's swift frontend, pynbody's SwiftSnap and
// swiftsimio. Numbers are 1-element arrays where SWIFT writes them so (swiftsimio reads [0]).
// Each function fills a group that the writer has created (see snapshot_layout.hpp).
#include "psph/io/hdf5_location.hpp"
#include "psph/io/snapshot_files.hpp"
#include "psph/io/snapshot_info.hpp"

namespace psph {

// /Header: Code = "SWIFT" (yt selects its swift frontend by it), Dimension, Time, BoxSize
// (3-vector), counts of SWIFT's 7 particle types (this file's and the snapshot's),
// NumFilesPerSnapshot, MassTable, no cosmology.
void fill_swift_header(const h5::Location& header, const FileCounts& counts,
                       const SnapshotInfo& info);
// /Units and /InternalCodeUnits: exactly SWIFT's five "Unit ... in cgs (U_x)" attributes
// (swiftsimio rejects any other attribute there).
void fill_swift_units(const h5::Location& units, const Units& internal);
// /Policy: "cosmological integration" = 0 (yt); its presence makes pynbody choose SwiftSnap.
void fill_swift_policy(const h5::Location& policy);
// /Cosmology: "Cosmological run" = [0] (pynbody).
void fill_swift_cosmology(const h5::Location& cosmology);
// /Parameters: the parameters as strings plus "InitialConditions:periodic" (yt's periodicity).
void fill_swift_parameters(const h5::Location& parameters, const SnapshotInfo& info);
// /Code: the program that really wrote the file (the Header's Code names the layout).
void fill_swift_code(const h5::Location& code);

}  // namespace psph
