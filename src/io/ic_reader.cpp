#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>

#include "psph/core/error.hpp"
#include "psph/io/gadget_binary.hpp"
#include "psph/io/hdf5_handle.hpp"
#include "psph/io/hdf5_input_error.hpp"
#include "psph/io/hdf5_read.hpp"
#include "psph/io/hdf5_read_rows.hpp"
#include "psph/io/ic_header.hpp"
#include "psph/io/initial_conditions.hpp"
#include "psph/ranks/ranks.hpp"
#include "psph/io/parallel_order.hpp"
#include "psph/io/row_range.hpp"

namespace psph {

namespace {

using Ids = std::vector<std::uint64_t>;

using h5::fail;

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

// The rows of the file's PartType0 datasets that this rank reads, [first, first + count) of
// total, and their particle IDs.
struct GasSlice {
  h5::Location gas;
  hsize_t first = 0;
  hsize_t count = 0;
  hsize_t total = 0;
  Ids ids;
};

// This rank's share [N r / size, N (r + 1) / size) of N = total rows.
GasSlice slice_of(const h5::Location& gas, hsize_t total, const Ranks& ranks) {
  const RowRange share = even_share(total, ranks.rank(), ranks.size());
  return GasSlice{gas, share.first, share.count, total, {}};
}

// The slice's rows of a dataset of shape (N) for cols = 1 or (N, 3) for cols = 3, all finite.
std::vector<double> read_field(const GasSlice& s, const std::string& name, hsize_t cols) {
  const std::string path = s.gas.child(name);
  // The shape is checked before the read: a small file may declare a huge sparse dataset.
  const h5::Table shape = h5::table_shape(s.gas, name);
  if (shape.cols != cols)
    fail(s.gas.file, path, fmt::format("shape ({}, {}); expected (N{})", shape.rows, shape.cols,
                                       cols == 1 ? "" : ", 3"));
  if (shape.rows != s.total)
    fail(s.gas.file, path, fmt::format("{} rows, but {} has {}", shape.rows,
                                       s.gas.child("ParticleIDs"), s.total));
  h5::Table t = h5::read_rows(s.gas, name, s.first, s.count);
  for (std::size_t k = 0; k < t.values.size(); ++k)
    if (!std::isfinite(t.values[k]))
      fail(s.gas.file, path, fmt::format("non-finite value {} for particle ID {}", t.values[k],
                                         s.ids[k / cols]));
  return std::move(t.values);
}

void read_vector(const GasSlice& s, const char* name, Vec3Field& out) {
  const std::vector<double> v = read_field(s, name, 3);
  for (std::size_t i = 0; i < s.ids.size(); ++i)
    for (int c = 0; c < 3; ++c) out[c][i] = v[3 * i + c];
}

// A scalar field whose every value satisfies ok (else "<problem> <value> for particle ID <id>").
std::vector<double> read_scalar(const GasSlice& s, const std::string& name, bool (*ok)(double),
                                const char* problem) {
  std::vector<double> v = read_field(s, name, 1);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!ok(v[i]))
      fail(s.gas.file, s.gas.child(name),
           fmt::format("{} {} for particle ID {}", problem, v[i], s.ids[i]));
  return v;
}

bool is_positive(double x) { return x > 0.0; }
bool is_non_negative(double x) { return x >= 0.0; }

void read_ids(GasSlice& s, const IcHeader& header) {
  s.ids = h5::read_unsigned_rows(s.gas, "ParticleIDs", s.first, s.count);
  if (header.num_gas && *header.num_gas != s.total)
    fail(s.gas.file, "/Header attribute NumPart_ThisFile",
         fmt::format("says {} gas particles, but {} has {}", *header.num_gas,
                     s.gas.child("ParticleIDs"), s.total));
}

// Collective: duplicates are looked for in all slices together (parallel_order.hpp).
void check_unique(const GasSlice& s, const Ranks& ranks) {
  if (const auto dup = IdOrder(s.ids, ranks).smallest_duplicate())
    fail(s.gas.file, s.gas.child("ParticleIDs"), fmt::format("duplicate particle ID {}", *dup));
}

void read_masses(const GasSlice& s, const IcHeader& header, Particles& p) {
  if (h5::has_member(s.gas, "Masses")) {
    p.mass = read_scalar(s, "Masses", is_positive, "non-positive mass");
  } else if (header.mass_table0 != 0.0) {
    if (!std::isfinite(header.mass_table0) || header.mass_table0 < 0.0)
      fail(s.gas.file, "/Header attribute MassTable",
           fmt::format("MassTable[0] = {} is not a positive mass", header.mass_table0));
    std::fill(p.mass.begin(), p.mass.end(), header.mass_table0);
  } else {
    fail(s.gas.file, s.gas.child("Masses"), "missing dataset, and Header MassTable[0] is 0");
  }
}

void read_thermal(const GasSlice& s, const IcHeader& header, InitialConditions& ic) {
  Particles& p = ic.particles;
  std::optional<std::string> name = first_present(s.gas, {"InternalEnergy", "InternalEnergies"});
  if (name) {
    ic.thermal = header.entropy_flag ? ThermalVariable::entropy : ThermalVariable::energy;
  } else if ((name = first_present(s.gas, {"Entropy", "Entropies"}))) {
    ic.thermal = ThermalVariable::entropy;
  } else {
    fail(s.gas.file, s.gas.child("InternalEnergy"), "missing dataset (need InternalEnergy or Entropy)");
  }
  const bool is_entropy = ic.thermal == ThermalVariable::entropy;
  (is_entropy ? p.entropy : p.internal_energy) =
      read_scalar(s, *name, is_non_negative, is_entropy ? "negative entropy" : "negative u");
}

void read_smoothing_length(const GasSlice& s, InitialConditions& ic) {
  if (const auto name = first_present(s.gas, {"SmoothingLength", "SmoothingLengths"})) {
    ic.particles.h = read_scalar(s, *name, is_non_negative, "negative smoothing length");
    ic.has_smoothing_length = true;
  }
}

// Each dataset is one step agreed by all ranks, so the error reported is that of the first bad
// dataset and, in it, of the lowest rank: the one a serial read reports.
void read_gas(const h5::Location& root, const IcHeader& header, InitialConditions& ic,
              const Ranks& ranks) {
  h5::Group group;
  GasSlice s;
  ranks.all_or_none([&] {
    group = h5::open_group(root, "PartType0");
    const h5::Location gas{group.get(), root.file, "/PartType0"};
    s = slice_of(gas, h5::rows_of(gas, "ParticleIDs"), ranks);
    read_ids(s, header);
  });
  ranks.all_or_none([&] { check_unique(s, ranks); });
  Particles& p = ic.particles;
  p.resize(s.ids.size());
  p.id = s.ids;
  ic.total_count = s.total;
  ic.first_row = s.first;
  ranks.all_or_none([&] { read_vector(s, "Coordinates", p.pos); });
  ranks.all_or_none([&] { read_vector(s, "Velocities", p.vel); });
  ranks.all_or_none([&] { read_masses(s, header, p); });
  ranks.all_or_none([&] { read_thermal(s, header, ic); });
  ranks.all_or_none([&] { read_smoothing_length(s, ic); });
}

InitialConditions read_hdf5(const std::string& resolved, const Ranks& ranks) {
  InitialConditions ic;
  ic.file = resolved;
  h5::File file;
  IcHeader header;
  ranks.all_or_none([&] {
    file = open_file(ic.file);
    header = read_ic_header(h5::Location{file.get(), ic.file, "/"});
    reject_other_particle_types(h5::Location{file.get(), ic.file, "/"}, header);
  });
  read_gas(h5::Location{file.get(), ic.file, "/"}, header, ic, ranks);
  ic.box_size = header.box_size;
  ic.time = header.time;
  return ic;
}

// A GADGET binary file is read whole by every rank, which then keeps its slice.
InitialConditions read_binary(const std::string& resolved, GadgetBinaryLayout layout,
                              const Ranks& ranks) {
  InitialConditions ic;
  ranks.all_or_none([&] { ic = read_gadget_binary(resolved, layout); });
  Particles& p = ic.particles;
  const RowRange share = even_share(p.size(), ranks.rank(), ranks.size());
  ic.total_count = p.size();
  ic.first_row = share.first;
  const auto first = static_cast<std::ptrdiff_t>(share.first);
  const auto end = static_cast<std::ptrdiff_t>(share.first + share.count);
  p.for_each_field([&](auto& field) {
    field.erase(field.begin() + end, field.end());
    field.erase(field.begin(), field.begin() + first);
  });
  return ic;
}

InitialConditions read_slices(const std::string& path, const Ranks& ranks) {
  const h5::QuietErrors quiet;
  std::string resolved;
  std::optional<GadgetBinaryLayout> layout;
  ranks.all_or_none([&] {
    resolved = resolve_path(path);
    layout = binary_layout(resolved);
  });
  return layout ? read_binary(resolved, *layout, ranks) : read_hdf5(resolved, ranks);
}

}  // namespace

InitialConditions read_initial_conditions(const std::string& path) {
  return read_slices(path, Ranks());
}

InitialConditions read_initial_conditions(const std::string& path, MPI_Comm comm) {
  return read_slices(path, Ranks(comm));
}

}  // namespace psph
