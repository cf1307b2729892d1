#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>

#include "psph/core/error.hpp"
#include "psph/io/gadget_binary.hpp"
#include "psph/io/hdf5_handle.hpp"
#include "psph/io/hdf5_read.hpp"
#include "psph/io/ic_header.hpp"
#include "psph/io/initial_conditions.hpp"

namespace psph {

namespace {

using Ids = std::vector<std::uint64_t>;

[[noreturn]] void fail(const std::string& file, const std::string& object, const std::string& what) {
  throw InputError(file + ": " + object + ": " + what);
}

std::string resolve_path(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return path;
  const bool has_suffix = path.ends_with(".hdf5");
  if (!has_suffix && std::filesystem::exists(path + ".hdf5", ec)) return path + ".hdf5";
  throw InputError(path + ": no such file" + (has_suffix ? "" : " (nor " + path + ".hdf5)"));
}

// The GADGET binary layout of a regular file without the HDF5 signature, judged by its first
// record marker; nullopt for HDF5 files, directories and anything else.
std::optional<GadgetBinaryLayout> binary_layout(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec) || H5Fis_hdf5(file.c_str()) > 0) return std::nullopt;
  return detect_gadget_binary(file);
}

h5::File open_file(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec) || H5Fis_hdf5(file.c_str()) <= 0)
    throw InputError(file + ": not an HDF5 file, nor a GADGET binary file (format 1 or 2)");
  h5::File handle(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!handle.valid()) throw InputError(file + ": cannot open" + h5::error_detail());
  return handle;
}

// The first of several accepted names (GADGET singular, SWIFT plural) present in the group.
std::optional<std::string> first_present(const h5::Location& gas,
                                         std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (h5::has_member(gas, name)) return name;
  return std::nullopt;
}

// A dataset of shape (N) for cols = 1 or (N, 3) for cols = 3, one row per ID, all finite.
std::vector<double> read_field(const h5::Location& gas, const std::string& name, hsize_t cols,
                               const Ids& ids) {
  const std::string path = gas.child(name);
  // The shape is checked before the read: a small file may declare a huge sparse dataset.
  h5::Table t = h5::table_shape(gas, name);
  if (t.cols != cols)
    fail(gas.file, path, fmt::format("shape ({}, {}); expected (N{})", t.rows, t.cols,
                                     cols == 1 ? "" : ", 3"));
  if (t.rows != ids.size())
    fail(gas.file, path, fmt::format("{} rows, but {} has {}", t.rows, gas.child("ParticleIDs"),
                                     ids.size()));
  t = h5::read_table(gas, name);
  for (std::size_t k = 0; k < t.values.size(); ++k)
    if (!std::isfinite(t.values[k]))
      fail(gas.file, path, fmt::format("non-finite value {} for particle ID {}", t.values[k],
                                       ids[k / cols]));
  return std::move(t.values);
}

void read_vector(const h5::Location& gas, const char* name, const Ids& ids, Vec3Field& out) {
  const std::vector<double> v = read_field(gas, name, 3, ids);
  for (std::size_t i = 0; i < ids.size(); ++i)
    for (int c = 0; c < 3; ++c) out[c][i] = v[3 * i + c];
}

// A scalar field whose every value satisfies ok (else "<problem> <value> for particle ID <id>").
std::vector<double> read_scalar(const h5::Location& gas, const std::string& name, const Ids& ids,
                                bool (*ok)(double), const char* problem) {
  std::vector<double> v = read_field(gas, name, 1, ids);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!ok(v[i]))
      fail(gas.file, gas.child(name), fmt::format("{} {} for particle ID {}", problem, v[i], ids[i]));
  return v;
}

bool is_positive(double x) { return x > 0.0; }
bool is_non_negative(double x) { return x >= 0.0; }

Ids read_ids(const h5::Location& gas, const IcHeader& header) {
  Ids ids = h5::read_unsigned(gas, "ParticleIDs");
  if (header.num_gas && *header.num_gas != ids.size())
    fail(gas.file, "/Header attribute NumPart_ThisFile",
         fmt::format("says {} gas particles, but {} has {}", *header.num_gas,
                     gas.child("ParticleIDs"), ids.size()));
  Ids sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end())
    fail(gas.file, gas.child("ParticleIDs"), fmt::format("duplicate particle ID {}", *dup));
  return ids;
}

void read_masses(const h5::Location& gas, const IcHeader& header, Particles& p) {
  if (h5::has_member(gas, "Masses")) {
    p.mass = read_scalar(gas, "Masses", p.id, is_positive, "non-positive mass");
  } else if (header.mass_table0 != 0.0) {
    if (!std::isfinite(header.mass_table0) || header.mass_table0 < 0.0)
      fail(gas.file, "/Header attribute MassTable",
           fmt::format("MassTable[0] = {} is not a positive mass", header.mass_table0));
    std::fill(p.mass.begin(), p.mass.end(), header.mass_table0);
  } else {
    fail(gas.file, gas.child("Masses"), "missing dataset, and Header MassTable[0] is 0");
  }
}

void read_thermal(const h5::Location& gas, const IcHeader& header, InitialConditions& ic) {
  Particles& p = ic.particles;
  std::optional<std::string> name = first_present(gas, {"InternalEnergy", "InternalEnergies"});
  if (name) {
    ic.thermal = header.entropy_flag ? ThermalVariable::entropy : ThermalVariable::energy;
  } else if ((name = first_present(gas, {"Entropy", "Entropies"}))) {
    ic.thermal = ThermalVariable::entropy;
  } else {
    fail(gas.file, gas.child("InternalEnergy"), "missing dataset (need InternalEnergy or Entropy)");
  }
  const bool is_entropy = ic.thermal == ThermalVariable::entropy;
  (is_entropy ? p.entropy : p.internal_energy) =
      read_scalar(gas, *name, p.id, is_non_negative, is_entropy ? "negative entropy" : "negative u");
}

void read_gas(const h5::Location& root, const IcHeader& header, InitialConditions& ic) {
  const h5::Group group = h5::open_group(root, "PartType0");
  const h5::Location gas{group.get(), root.file, "/PartType0"};
  Ids ids = read_ids(gas, header);
  Particles& p = ic.particles;
  p.resize(ids.size());
  p.id = std::move(ids);
  read_vector(gas, "Coordinates", p.id, p.pos);
  read_vector(gas, "Velocities", p.id, p.vel);
  read_masses(gas, header, p);
  read_thermal(gas, header, ic);
  if (const auto name = first_present(gas, {"SmoothingLength", "SmoothingLengths"})) {
    p.h = read_scalar(gas, *name, p.id, is_non_negative, "negative smoothing length");
    ic.has_smoothing_length = true;
  }
}

}  // namespace

InitialConditions read_initial_conditions(const std::string& path) {
  const h5::QuietErrors quiet;
  const std::string resolved = resolve_path(path);
  if (const auto layout = binary_layout(resolved)) return read_gadget_binary(resolved, *layout);
  InitialConditions ic;
  ic.file = resolved;
  const h5::File file = open_file(ic.file);
  const h5::Location root{file.get(), ic.file, "/"};
  const IcHeader header = read_ic_header(root);
  reject_other_particle_types(root, header);
  read_gas(root, header, ic);
  ic.box_size = header.box_size;
  ic.time = header.time;
  return ic;
}

}  // namespace psph
