#pragma once
#include <hdf5.h>

#include <string>
#include <string_view>

namespace psph::h5 {

// An open HDF5 file, group or dataset (not owned) with the names that error messages quote:
// every failure reads "<file>: <path>: <problem>".
struct Location {
  hid_t id;
  std::string file;  // the file on disk
  std::string path;  // HDF5 path of the object, "/" for the root group

  // HDF5 path of a member of this group.
  std::string child(std::string_view name) const {
    std::string out = path == "/" ? std::string() : path;
    out += '/';
    out += name;
    return out;
  }
  // How messages name an attribute of this object.
  std::string attribute(std::string_view name) const {
    std::string out = path;
    out += " attribute ";
    out += name;
    return out;
  }
};

}  // namespace psph::h5
