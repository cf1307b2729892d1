#pragma once
// HDF5 property lists for files shared by MPI ranks (HDF5's MPI-IO driver, H5Pset_fapl_mpio), or
// the defaults for a single process without MPI, so that one writer serves both cases.
#include <hdf5.h>

#include "psph/io/hdf5_handle.hpp"
#include "psph/ranks/ranks.hpp"

namespace psph::h5 {

using PropertyList = Handle<H5Pclose>;

// File access: MPI-IO on ranks.comm() with collective metadata writes; without MPI, the default
// (POSIX) driver. Throws psph::RunError if HDF5 refuses.
PropertyList file_access(const Ranks& ranks);

// Data transfer: collective MPI-IO (every rank of the file calls H5Dwrite, with or without rows);
// without MPI, the default.
PropertyList data_transfer(const Ranks& ranks);

}  // namespace psph::h5
