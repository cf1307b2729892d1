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
#include "psph/io/ic_collisionless.hpp"
#include "psph/io/ic_group_rows.hpp"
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

// This rank's share [N r / size, N (r + 1) / size) of the N = total rows of /PartType0.
GroupRows slice_of(const h5::Location& gas, hsize_t total, const Ranks& ranks) {
  const RowRange share = even_share(total, ranks.rank(), ranks.size());
  return GroupRows{gas, 0, share.first, share.count, total, {}};
}

// Collective: duplicates are looked for in all slices together (parallel_order.hpp), of the gas
// and of the collisionless particles (of which each rank also holds a slice).
void check_unique(const std::string& file, const GroupRows& gas, const Collisionless& others,
                  const Ranks& ranks) {
  Ids ids = gas.ids;
  ids.insert(ids.end(), others.id.begin(), others.id.end());
  const bool any_others = ranks.sum(static_cast<std::uint64_t>(others.size())) > 0;
  const std::string where = any_others ? std::string("/PartType*/ParticleIDs")
                                       : std::string("/PartType0/ParticleIDs");
  if (const auto dup = IdOrder(ids, ranks).smallest_duplicate())
    fail(file, where, fmt::format("duplicate particle ID {}", *dup));
}

void read_thermal(const GroupRows& s, const IcHeader& header, InitialConditions& ic) {
  Particles& p = ic.particles;
  std::optional<std::string> name = first_present(s.group, {"InternalEnergy", "InternalEnergies"});
  if (name) {
    ic.thermal = header.entropy_flag ? ThermalVariable::entropy : ThermalVariable::energy;
  } else if ((name = first_present(s.group, {"Entropy", "Entropies"}))) {
    ic.thermal = ThermalVariable::entropy;
  } else {
    fail(s.group.file, s.group.child("InternalEnergy"),
         "missing dataset (need InternalEnergy or Entropy)");
  }
  const bool is_entropy = ic.thermal == ThermalVariable::entropy;
  (is_entropy ? p.entropy : p.internal_energy) =
      read_group_scalar(s, *name, is_non_negative, is_entropy ? "negative entropy" : "negative u");
}

void read_smoothing_length(const GroupRows& s, InitialConditions& ic) {
  if (const auto name = first_present(s.group, {"SmoothingLength", "SmoothingLengths"})) {
    ic.particles.h = read_group_scalar(s, *name, is_non_negative, "negative smoothing length");
    ic.has_smoothing_length = true;
  }
}

// Each dataset is one step agreed by all ranks, so the error reported is that of the first bad
// dataset and, in it, of the lowest rank: the one a serial read reports. Without a PartType0
// group a file of collisionless particles only has no gas.
void read_gas(const h5::Location& root, const IcHeader& header, InitialConditions& ic,
              const Ranks& ranks) {
  const bool any_collisionless = ranks.sum(static_cast<std::uint64_t>(ic.collisionless.size())) > 0;
  h5::Group group;
  GroupRows s;
  bool present = true;
  ranks.all_or_none([&] {
    present = h5::has_member(root, "PartType0") || !any_collisionless;
    if (!present) return;
    group = h5::open_group(root, "PartType0");
    const h5::Location gas{group.get(), root.file, "/PartType0"};
    s = slice_of(gas, h5::rows_of(gas, "ParticleIDs"), ranks);
    read_group_ids(s, header);
  });
  ranks.all_or_none([&] { check_unique(root.file, s, ic.collisionless, ranks); });
  if (!present) return;
  Particles& p = ic.particles;
  p.resize(s.ids.size());
  p.id = s.ids;
  ic.total_count = s.total;
  ic.first_row = s.first;
  ranks.all_or_none([&] { read_group_vector(s, "Coordinates", p.pos); });
  ranks.all_or_none([&] { read_group_vector(s, "Velocities", p.vel); });
  ranks.all_or_none([&] { p.mass = read_group_masses(s, header); });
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
    reject_unknown_particle_types(h5::Location{file.get(), ic.file, "/"}, header);
  });
  const h5::Location root{file.get(), ic.file, "/"};
  ic.collisionless = read_collisionless_types(root, header, ranks);
  read_gas(h5::Location{file.get(), ic.file, "/"}, header, ic, ranks);
  ic.box_size = header.box_size;
  ic.time = header.time;
  return ic;
}

// Keeps this rank's share of the particles of p (every field), which every rank holds alike.
template <class P>
RowRange keep_share(P& p, const Ranks& ranks) {
  const RowRange share = even_share(p.size(), ranks.rank(), ranks.size());
  const auto first = static_cast<std::ptrdiff_t>(share.first);
  const auto end = static_cast<std::ptrdiff_t>(share.first + share.count);
  p.for_each_field([&](auto& field) {
    field.erase(field.begin() + end, field.end());
    field.erase(field.begin(), field.begin() + first);
  });
  return share;
}

// A GADGET binary file is read whole by every rank, which then keeps its slice of the gas and
// of the collisionless particles.
InitialConditions read_binary(const std::string& resolved, GadgetBinaryLayout layout,
                              const Ranks& ranks) {
  InitialConditions ic;
  ranks.all_or_none([&] { ic = read_gadget_binary(resolved, layout); });
  ic.total_count = ic.particles.size();
  ic.first_row = keep_share(ic.particles, ranks).first;
  keep_share(ic.collisionless, ranks);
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
