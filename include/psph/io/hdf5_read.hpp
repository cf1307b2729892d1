#pragma once
// Reading attributes and datasets with the HDF5 C API, for input files. Every function throws
// psph::InputError("<file>: <object>: <problem>") when the object is missing or unreadable.
// Numbers of any stored width (float32, float64, integers) are converted by HDF5.
#include <cstdint>
#include <string>
#include <vector>

#include "psph/io/hdf5_handle.hpp"
#include "psph/io/hdf5_location.hpp"

namespace psph::h5 {

bool has_member(const Location& group, const std::string& name);
bool has_attribute(const Location& object, const std::string& name);
Group open_group(const Location& parent, const std::string& name);

// Every element of a numeric attribute of any shape (scalar or array), converted to double.
std::vector<double> read_attribute(const Location& object, const std::string& name);

// A numeric dataset of shape (rows) or (rows, cols), converted to double, row-major.
struct Table {
  std::vector<double> values;
  hsize_t rows = 0;
  hsize_t cols = 1;
};
Table read_table(const Location& group, const std::string& name);

// Number of rows (first dimension) of a dataset.
hsize_t rows_of(const Location& group, const std::string& name);

// rows and cols of a dataset of rank 1 or 2, without reading it (values stay empty).
Table table_shape(const Location& group, const std::string& name);

// A rank-1 integer dataset whose values are all non-negative.
std::vector<std::uint64_t> read_unsigned(const Location& group, const std::string& name);

}  // namespace psph::h5
