#include "psph/io/hdf5_handle.hpp"

namespace psph::h5 {

namespace {

// H5Ewalk2 visits frames from the innermost (where HDF5 detected the problem) outwards.
herr_t keep_innermost(unsigned n, const H5E_error2_t* err, void* out) {
  if (n == 0 && err->desc != nullptr) *static_cast<std::string*>(out) = err->desc;
  return 0;
}

}  // namespace

std::string error_detail() {
  std::string desc;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &desc);
  return desc.empty() ? std::string() : " (HDF5: " + desc + ")";
}

}  // namespace psph::h5
