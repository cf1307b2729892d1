#include "psph/io/snapshot_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <span>
#include <type_traits>
#include <variant>
#include <vector>

#include "psph/core/error.hpp"
#include "psph/io/hdf5_handle.hpp"
#include "psph/io/hdf5_write.hpp"
#include "psph/io/snapshot_fields.hpp"
#include "psph/io/snapshot_layout.hpp"

namespace psph {

namespace {

// Row-major (N, 3) copy of a structure-of-arrays vector field.
std::vector<double> interleave(const Vec3Field& v) {
  std::vector<double> out(3 * v[0].size());
  for (std::size_t i = 0; i < v[0].size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = v[c][i];
  return out;
}

void check_length(std::size_t length, std::size_t n, const h5::Location& gas, const char* name) {
  if (length != n)
    throw RunError(gas.file + ": " + gas.child(name) + ": particle field has " +
                   std::to_string(length) + " entries for " + std::to_string(n) + " particles");
}

h5::Dataset write_field_data(const h5::Location& gas, const char* name, const SnapshotField& f,
                             const Particles& p) {
  return std::visit(
      [&](auto member) {
        const auto& field = p.*member;
        if constexpr (std::is_same_v<std::decay_t<decltype(field)>, Vec3Field>) {
          for (const auto& component : field) check_length(component.size(), p.size(), gas, name);
          return h5::write_dataset(gas, name, std::span<const double>(interleave(field)), 3);
        } else {
          check_length(field.size(), p.size(), gas, name);
          return h5::write_dataset(gas, name, std::span(field), 1);
        }
      },
      f.member);
}

void write_gas_group(const h5::Location& root, const Particles& p, const SnapshotInfo& info,
                     const SnapshotWriteHook& hook) {
  const h5::Group group = h5::create_group(root, "PartType0");
  const h5::Location gas{group.get(), root.file, root.child("PartType0")};
  const SnapshotLayout& layout = snapshot_layout(info.format);
  for (const SnapshotField& f : snapshot_fields()) {
    if (!f.wanted(info)) continue;
    const char* name = f.name_in(info.format);
    const h5::Dataset dset = write_field_data(gas, name, f, p);
    layout.write_dataset_units(h5::Location{dset.get(), gas.file, gas.child(name)}, f, info);
    if (hook) hook(gas.child(name));
  }
}

// Data written by H5Fclose may still sit in the page cache: make them durable before the rename.
void sync_to_disk(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY);
  const bool ok = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  if (!ok) throw RunError(file.string() + ": cannot sync the written file to disk");
}

void write_file(const std::filesystem::path& file, const Particles& p, const SnapshotInfo& info,
                const SnapshotWriteHook& hook) {
  h5::File handle(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!handle.valid()) throw RunError(file.string() + ": cannot create file" + h5::error_detail());
  const h5::Location root{handle.get(), file.string(), "/"};
  for (const SnapshotGroup& g : snapshot_layout(info.format).groups) {
    const h5::Group group = h5::create_group(root, g.name);
    g.fill(h5::Location{group.get(), root.file, root.child(g.name)}, p.size(), info);
    if (hook) hook(root.child(g.name));
  }
  write_gas_group(root, p, info, hook);
  if (hook) hook(root.child("PartType0"));
  if (!handle.close()) throw RunError(file.string() + ": closing failed" + h5::error_detail());
  sync_to_disk(file);
}

void move_into_place(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec)
    throw RunError(to.string() + ": cannot rename the finished " + from.string() + " to it: " +
                   ec.message());
}

}  // namespace

void write_snapshot(const std::filesystem::path& path, const Particles& p, const SnapshotInfo& info,
                    const SnapshotWriteHook& after_each_object) {
  const h5::QuietErrors quiet;
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  try {
    write_file(temporary, p, info, after_each_object);
    move_into_place(temporary, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

}  // namespace psph
