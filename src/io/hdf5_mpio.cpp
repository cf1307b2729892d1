#include "psph/io/hdf5_mpio.hpp"

#include "psph/core/error.hpp"

namespace psph::h5 {

PropertyList file_access(const Ranks& ranks) {
  PropertyList fapl(H5Pcreate(H5P_FILE_ACCESS));
  const bool ok = fapl.valid() &&
                  (ranks.comm() == MPI_COMM_NULL ||
                   (H5Pset_fapl_mpio(fapl.get(), ranks.comm(), MPI_INFO_NULL) >= 0 &&
                    H5Pset_coll_metadata_write(fapl.get(), true) >= 0));
  if (!ok) throw RunError("HDF5: cannot set up MPI-IO file access" + error_detail());
  return fapl;
}

PropertyList data_transfer(const Ranks& ranks) {
  PropertyList dxpl(H5Pcreate(H5P_DATASET_XFER));
  const bool ok = dxpl.valid() && (ranks.comm() == MPI_COMM_NULL ||
                                   H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE) >= 0);
  if (!ok) throw RunError("HDF5: cannot set up collective MPI-IO transfers" + error_detail());
  return dxpl;
}

}  // namespace psph::h5
