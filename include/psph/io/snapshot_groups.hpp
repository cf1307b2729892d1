#pragma once
// The attributes of the groups besides PartType0 in the GADGET layout (its section in
// docs/snapshot-readers.md), and the parts both layouts share. Each function
// fills a group that the writer has created (see snapshot_layout.hpp for the order).
#include <string>

#include "psph/io/hdf5_location.hpp"
#include "psph/io/snapshot_files.hpp"
#include "psph/io/snapshot_info.hpp"

namespace psph {

// /Header: particle counts (this file's, the snapshot's, NumFilesPerSnapshot), MassTable, Time,
// BoxSize, cosmology (none) and the GADGET flags.
void fill_gadget_header(const h5::Location& header, const FileCounts& counts,
                        const SnapshotInfo& info);
// /Units: the internal units in cgs (pynbody reads them; yt assumes kpc, km/s, 1e10 Msun).
void fill_gadget_units(const h5::Location& units, const Units& internal);
// /Parameters: the parameters (below), plus BoxSize and Time_GYR as numbers (see .cpp).
void fill_gadget_parameters(const h5::Location& parameters, const SnapshotInfo& info);

// Both layouts: one fixed-length string attribute per parameter used, named by
// stored_parameter_name().
void write_parameter_strings(const h5::Location& parameters, const SnapshotInfo& info);
// Both layouts: /HydroScheme, with formulation, kernel, N_ngb, gamma and the smoothing-length
// convention; numbers are scalars (gadget) or 1-element arrays (swift).
void fill_hydro_scheme(const h5::Location& scheme, const SnapshotInfo& info);

// The name under which a parameter is stored in /Parameters: its own, or "psph:<name>" when it
// would shadow a Header attribute (yt's gadget frontend merges /Parameters over /Header).
std::string stored_parameter_name(const std::string& name);

}  // namespace psph
