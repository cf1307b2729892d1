#include "psph/io/snapshot_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <exception>
#include <optional>
#include <span>
#include <type_traits>
#include <variant>
#include <vector>

#include "psph/core/error.hpp"
#include "psph/io/hdf5_handle.hpp"
#include "psph/io/hdf5_mpio.hpp"
#include "psph/io/hdf5_write.hpp"
#include "psph/ranks/ranks.hpp"
#include "psph/io/parallel_order.hpp"
#include "psph/io/row_range.hpp"
#include "psph/io/snapshot_fields.hpp"
#include "psph/io/snapshot_files.hpp"
#include "psph/io/snapshot_layout.hpp"

namespace psph {

namespace {

namespace fs = std::filesystem;

// One file of the snapshot, as this rank sees it.
struct Part {
  fs::path final_name, temporary;
  RowRange rows;                   // its rows of the ParticleIDs order
  std::optional<Ranks> writers;  // the ranks holding some of them; nullopt: not this rank
  h5::File file;
  h5::Group gas;  // its /PartType0 while the datasets are written
  h5::PropertyList transfer;

  h5::Location root() const { return {file.get(), temporary.string(), "/"}; }
  h5::Location gas_group() const { return {gas.get(), temporary.string(), "/PartType0"}; }
};

// One dataset's values for this rank's run of the ParticleIDs order, cols per particle.
struct Column {
  std::variant<std::vector<double>, std::vector<std::uint64_t>> values;
  hsize_t cols;
};

// Collective: the files of the snapshot, each with the ranks that write it (those holding some of
// its rows; rank 0 for a file without particles).
std::vector<Part> plan_parts(const fs::path& path, const IdOrder& order, const Ranks& ranks,
                             int num_files) {
  const RowRange mine{order.first(), order.size()};
  const auto root_pid = ranks.from_root(static_cast<std::uint64_t>(::getpid()));
  std::vector<Part> parts(static_cast<std::size_t>(num_files));
  for (int k = 0; k < num_files; ++k) {
    Part& part = parts[k];
    part.final_name = snapshot_file_name(path, k, num_files);
    part.temporary = temporary_file_name(part.final_name, root_pid);
    part.rows = even_share(order.total(), k, num_files);
    const bool member = part.rows.count == 0 ? ranks.is_root() : overlap(part.rows, mine).count > 0;
    part.writers = ranks.subgroup(member);
  }
  return parts;
}

// One step of the write, agreed by all ranks: write(part) for each file this rank writes, then
// hook(object) once per file. The first exception is rethrown only after every file had its
// turn, so that no rank skips a collective call on another file.
void step(std::vector<Part>& parts, const Ranks& ranks, const std::string& object,
          const SnapshotWriteHook& hook, const std::function<void(Part&)>& write) {
  ranks.all_or_none([&] {
    std::exception_ptr first;
    for (Part& part : parts) {
      try {
        if (part.writers) write(part);
        if (hook && !object.empty()) hook(object);
      } catch (...) {
        if (!first) first = std::current_exception();
      }
    }
    if (first) std::rethrow_exception(first);
  });
}

void check_length(std::size_t length, std::size_t n, const fs::path& path, const char* name) {
  if (length < n)
    throw RunError(path.string() + ": /PartType0/" + name + ": particle field has " +
                   std::to_string(length) + " entries for " + std::to_string(n) + " particles");
}

void check_fields(const Particles& p, std::size_t n, const SnapshotInfo& info, const fs::path& path) {
  for (const SnapshotField& f : snapshot_fields()) {
    if (!f.wanted(info)) continue;
    std::visit(
        [&](auto member) {
          const auto& field = p.*member;
          if constexpr (std::is_same_v<std::decay_t<decltype(field)>, Vec3Field>) {
            for (const auto& c : field) check_length(c.size(), n, path, f.name_in(info.format));
          } else {
            check_length(field.size(), n, path, f.name_in(info.format));
          }
        },
        f.member);
  }
}

// Collective: field f of every rank's first n particles, for this rank's run of the ID order;
// vectors as (N, 3) rows.
Column sorted_column(const SnapshotField& f, const Particles& p, std::size_t n, const IdOrder& order) {
  return std::visit(
      [&](auto member) -> Column {
        const auto& field = p.*member;
        if constexpr (std::is_same_v<std::decay_t<decltype(field)>, Vec3Field>) {
          std::vector<double> rows(3 * order.size());
          for (int c = 0; c < 3; ++c) {
            const std::vector<double> component = order.apply(std::span(field[c]).first(n));
            for (std::size_t i = 0; i < component.size(); ++i) rows[3 * i + c] = component[i];
          }
          return {std::move(rows), 3};
        } else {
          return {order.apply(std::span(field).first(n)), 1};
        }
      },
      f.member);
}

// Collective over the part's writers: its rows of the column as dataset name of its /PartType0.
void write_column(Part& part, const SnapshotField& f, const Column& column, const IdOrder& order,
                  const SnapshotInfo& info) {
  const char* name = f.name_in(info.format);
  const h5::Location gas = part.gas_group();
  const bool ids = std::holds_alternative<std::vector<std::uint64_t>>(column.values);
  const h5::Dataset dset = h5::create_dataset(gas, name, ids ? H5T_STD_U64LE : H5T_IEEE_F64LE,
                                              part.rows.count, column.cols);
  const h5::Location where{dset.get(), gas.file, gas.child(name)};
  snapshot_layout(info.format).write_dataset_units(where, f, info);
  const RowRange held = overlap(part.rows, {order.first(), order.size()});
  const std::size_t from = held.count == 0 ? 0 : (held.first - order.first()) * column.cols;
  std::visit(
      [&](const auto& values) {
        h5::write_rows(where, std::span(values).subspan(from, held.count * column.cols),
                       held.first - part.rows.first, column.cols, part.transfer.get());
      },
      column.values);
}

void create_file(Part& part) {
  const h5::PropertyList access = h5::file_access(*part.writers);
  part.file = h5::File(H5Fcreate(part.temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()));
  if (!part.file.valid())
    throw RunError(part.temporary.string() + ": cannot create file" + h5::error_detail());
  part.transfer = h5::data_transfer(*part.writers);
}

void write_groups(std::vector<Part>& parts, const Ranks& ranks, std::uint64_t total,
                  const SnapshotInfo& info, const SnapshotWriteHook& hook) {
  for (const SnapshotGroup& g : snapshot_layout(info.format).groups) {
    step(parts, ranks, std::string("/") + g.name, hook, [&](Part& part) {
      const FileCounts counts{part.rows.count, total, static_cast<int>(parts.size())};
      const h5::Group group = h5::create_group(part.root(), g.name);
      g.fill(h5::Location{group.get(), part.temporary.string(), part.root().child(g.name)}, counts,
             info);
    });
  }
}

void write_gas(std::vector<Part>& parts, const Ranks& ranks, const Particles& p, std::size_t n,
               const IdOrder& order, const SnapshotInfo& info, const SnapshotWriteHook& hook) {
  step(parts, ranks, "", hook,
       [&](Part& part) { part.gas = h5::create_group(part.root(), "PartType0"); });
  for (const SnapshotField& f : snapshot_fields()) {
    if (!f.wanted(info)) continue;
    const Column column = sorted_column(f, p, n, order);
    step(parts, ranks, std::string("/PartType0/") + f.name_in(info.format), hook,
         [&](Part& part) { write_column(part, f, column, order, info); });
  }
  step(parts, ranks, "/PartType0", hook, [](Part& part) { part.gas.close(); });
}

// Data written by H5Fclose may still sit in the page cache: make them durable before the rename.
void sync_to_disk(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY);
  const bool ok = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  if (!ok) throw RunError(file.string() + ": cannot sync the written file to disk");
}

// Collective per file: close it (every writer), then the first writer syncs it.
void close_and_sync(Part& part) {
  if (!part.file.close())
    throw RunError(part.temporary.string() + ": closing failed" + h5::error_detail());
  if (part.writers->is_root()) sync_to_disk(part.temporary);
}

void move_into_place(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec)
    throw RunError(to.string() + ": cannot rename the finished " + from.string() + " to it: " +
                   ec.message());
}

// Rank 0 renames the finished files, the .0 file last, so that a reader who finds it finds the
// whole snapshot. If a rename fails, the files already renamed are removed: a set mixing two
// snapshots would be worse than none.
void publish(const std::vector<Part>& parts, const Ranks& ranks) {
  ranks.all_or_none([&] {
    if (!ranks.is_root()) return;
    std::size_t k = parts.size();
    try {
      for (; k-- > 0;) move_into_place(parts[k].temporary, parts[k].final_name);
    } catch (...) {
      std::error_code ignored;
      for (std::size_t done = k + 1; done < parts.size(); ++done)
        fs::remove(parts[done].final_name, ignored);
      throw;
    }
  });
}

// After a failure agreed by all ranks: close what is open (collective, in file order on every
// rank), then rank 0 removes the temporary files.
void abandon(std::vector<Part>& parts, const Ranks& ranks) {
  for (Part& part : parts) {
    part.gas.close();
    part.file.close();
  }
  ranks.barrier();
  std::error_code ignored;
  if (ranks.is_root())
    for (const Part& part : parts) fs::remove(part.temporary, ignored);
}

void write_parts(const fs::path& path, const Particles& p, std::size_t n, const SnapshotInfo& info,
                 const Ranks& ranks, int num_files, const SnapshotWriteHook& hook) {
  const h5::QuietErrors quiet;
  if (num_files < 1)
    throw RunError(path.string() + ": NumFilesPerSnapshot = " + std::to_string(num_files) +
                   "; need at least 1");
  ranks.all_or_none([&] { check_fields(p, n, info, path); });
  const IdOrder order(std::span(p.id).first(n), ranks);
  std::vector<Part> parts = plan_parts(path, order, ranks, num_files);
  ranks.all_or_none([&] {
    if (ranks.is_root())
      for (const Part& part : parts) remove_leftover_temporaries(part.final_name);
  });
  try {
    step(parts, ranks, "", hook, create_file);
    write_groups(parts, ranks, order.total(), info, hook);
    write_gas(parts, ranks, p, n, order, info, hook);
    step(parts, ranks, "", hook, close_and_sync);
    publish(parts, ranks);
  } catch (...) {
    abandon(parts, ranks);
    throw;
  }
}

}  // namespace

void write_snapshot(const fs::path& path, const Particles& owned, std::size_t n_owned,
                    const SnapshotInfo& info, MPI_Comm comm, int num_files,
                    const SnapshotWriteHook& after_each_object) {
  write_parts(path, owned, n_owned, info, Ranks(comm), num_files, after_each_object);
}

void write_snapshot(const fs::path& path, const Particles& p, const SnapshotInfo& info,
                    const SnapshotWriteHook& after_each_object) {
  write_parts(path, p, p.size(), info, Ranks(), 1, after_each_object);
}

}  // namespace psph
