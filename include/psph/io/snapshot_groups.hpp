#pragma once
// The groups of a snapshot besides PartType0 (GADGET flavour of
// /work/shared/formats/snapshot-readers.md, section 3), each created in the file's root group.
#include <cstddef>
#include <string>

#include "psph/io/hdf5_location.hpp"
#include "psph/io/snapshot_info.hpp"

namespace psph {

// /Header: particle counts, MassTable, Time, BoxSize, cosmology (none) and the GADGET flags.
void write_header_group(const h5::Location& root, std::size_t num_gas, const SnapshotInfo& info);
// /Units: the internal units in cgs (pynbody reads them; yt assumes kpc, km/s, 1e10 Msun).
void write_units_group(const h5::Location& root, const Units& units);
// /Parameters: one fixed-length string per parameter used, plus BoxSize and Time_GYR (see .cpp).
void write_parameters_group(const h5::Location& root, const SnapshotInfo& info);
// /HydroScheme: formulation, kernel, N_ngb, gamma and the smoothing-length convention.
void write_hydro_scheme_group(const h5::Location& root, const SnapshotInfo& info);

// The name under which a parameter is stored in /Parameters: its own, or "psph:<name>" when it
// would shadow a Header attribute (yt merges /Parameters over /Header).
std::string stored_parameter_name(const std::string& name);

}  // namespace psph
