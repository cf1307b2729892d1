#pragma once
// RAII ownership of HDF5 C-API identifiers, and a scope that silences HDF5's error printing.
#include <hdf5.h>

#include <string>
#include <utility>

namespace psph::h5 {

// Owns one HDF5 identifier and releases it with the matching H5?close function.
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      release();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { release(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

  // Releases now and reports whether HDF5 succeeded (a destructor cannot report a failed close,
  // which for a file is where buffered data reach the disk).
  bool close() {
    const bool ok = !valid() || Close(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
  }

 private:
  void release() {
    if (valid()) Close(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Dataspace = Handle<H5Sclose>;
using Datatype = Handle<H5Tclose>;
using Attribute = Handle<H5Aclose>;

// While alive, HDF5 prints nothing to stderr on failure (our callers turn failures into one-line
// messages instead); the previous automatic handler is restored on exit.
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// The innermost description on the current thread's HDF5 error stack, as " (HDF5: ...)", or ""
// when the stack is empty. Call it right after the failing HDF5 call.
std::string error_detail();

}  // namespace psph::h5
