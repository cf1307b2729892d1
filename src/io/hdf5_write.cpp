#include "psph/io/hdf5_write.hpp"

#include "psph/core/error.hpp"

namespace psph::h5 {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& object, const std::string& what) {
  throw RunError(file + ": " + object + ": " + what + error_detail());
}

// Scalar (rank 0) when n == 0, otherwise rank 1 of length n.
Dataspace make_space(hsize_t n) {
  return Dataspace(n == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr));
}

void write_raw_attribute(const Location& object, const std::string& name, hid_t file_type,
                         hid_t memory_type, const void* data, hsize_t n) {
  const Dataspace space = make_space(n);
  const Attribute attr(H5Acreate2(object.id, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                  H5P_DEFAULT));
  if (!space.valid() || !attr.valid()) fail(object.file, object.attribute(name), "cannot create");
  if (H5Awrite(attr.get(), memory_type, data) < 0)
    fail(object.file, object.attribute(name), "cannot write");
}

Dataset write_raw_dataset(const Location& group, const std::string& name, hid_t file_type,
                          hid_t memory_type, const void* data, hsize_t count, hsize_t cols) {
  const hsize_t dims[2] = {count / cols, cols};
  const Dataspace space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr));
  Dataset dset(H5Dcreate2(group.id, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT));
  if (!space.valid() || !dset.valid()) fail(group.file, group.child(name), "cannot create dataset");
  if (count > 0 && H5Dwrite(dset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(group.file, group.child(name), "cannot write dataset");
  return dset;
}

}  // namespace

Group create_group(const Location& parent, const std::string& name) {
  Group group(H5Gcreate2(parent.id, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!group.valid()) fail(parent.file, parent.child(name), "cannot create group");
  return group;
}

void write_attribute(const Location& object, const std::string& name, double value) {
  write_raw_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, 0);
}

void write_attribute(const Location& object, const std::string& name, std::int32_t value) {
  write_raw_attribute(object, name, H5T_STD_I32LE, H5T_NATIVE_INT32, &value, 0);
}

void write_attribute(const Location& object, const std::string& name, std::span<const double> values) {
  write_raw_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size());
}

void write_attribute(const Location& object, const std::string& name, std::span<const float> values) {
  write_raw_attribute(object, name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, values.data(), values.size());
}

void write_attribute(const Location& object, const std::string& name,
                     std::span<const std::int64_t> values) {
  write_raw_attribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, values.data(), values.size());
}

void write_attribute(const Location& object, const std::string& name,
                     std::span<const std::int32_t> values) {
  write_raw_attribute(object, name, H5T_STD_I32LE, H5T_NATIVE_INT32, values.data(), values.size());
}

void write_attribute(const Location& object, const std::string& name,
                     std::span<const std::uint32_t> values) {
  write_raw_attribute(object, name, H5T_STD_U32LE, H5T_NATIVE_UINT32, values.data(), values.size());
}

void write_string_attribute(const Location& object, const std::string& name, std::string_view value) {
  const Datatype type(H5Tcopy(H5T_C_S1));
  // Room for the terminating NUL, so that readers relying on NULLTERM find it.
  if (!type.valid() || H5Tset_size(type.get(), value.size() + 1) < 0 ||
      H5Tset_strpad(type.get(), H5T_STR_NULLTERM) < 0)
    fail(object.file, object.attribute(name), "cannot make a string type");
  const std::string text(value);  // NUL-terminated copy
  write_raw_attribute(object, name, type.get(), type.get(), text.c_str(), 0);
}

Dataset write_dataset(const Location& group, const std::string& name, std::span<const double> values,
                      hsize_t cols) {
  return write_raw_dataset(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(),
                           values.size(), cols);
}

Dataset write_dataset(const Location& group, const std::string& name,
                      std::span<const std::uint64_t> values, hsize_t cols) {
  return write_raw_dataset(group, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, values.data(),
                           values.size(), cols);
}

}  // namespace psph::h5
