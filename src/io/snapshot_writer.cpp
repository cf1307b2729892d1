#include "psph/io/snapshot_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <exception>
#include <optional>
#include <string>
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
  std::vector<RowRange> rows;    // per particle group: its rows of the group's ParticleIDs order
  std::optional<Ranks> writers;  // the ranks holding some of them; nullopt: not this rank
  h5::File file;
  h5::Group group;  // the /PartType<k> being written
  std::string group_path;
  h5::PropertyList transfer;

  h5::Location root() const { return {file.get(), temporary.string(), "/"}; }
  h5::Location open_group() const { return {group.get(), temporary.string(), group_path}; }
};

// One /PartType<k> group of the snapshot: its particles' ID order over all ranks.
struct TypeGroup {
  int type;
  IdOrder order;
  std::string path() const { return "/PartType" + std::to_string(type); }
};

// One dataset's values for this rank's run of the ParticleIDs order, cols per particle.
struct Column {
  std::variant<std::vector<double>, std::vector<std::uint64_t>> values;
  hsize_t cols;
};

// Collective: the files of the snapshot, each with the ranks that write it (those holding some of
// its rows of some group; rank 0 for a file without particles).
std::vector<Part> plan_parts(const fs::path& path, const std::vector<TypeGroup>& groups,
                             const Ranks& ranks, int num_files) {
  const auto root_pid = ranks.from_root(static_cast<std::uint64_t>(::getpid()));
  std::vector<Part> parts(static_cast<std::size_t>(num_files));
  for (int k = 0; k < num_files; ++k) {
    Part& part = parts[k];
    part.final_name = snapshot_file_name(path, k, num_files);
    part.temporary = temporary_file_name(part.final_name, root_pid);
    bool empty = true, member = false;
    for (const TypeGroup& g : groups) {
      part.rows.push_back(even_share(g.order.total(), k, num_files));
      empty = empty && part.rows.back().count == 0;
      member = member || overlap(part.rows.back(), {g.order.first(), g.order.size()}).count > 0;
    }
    part.writers = ranks.subgroup(empty ? ranks.is_root() : member);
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

void check_length(std::size_t length, std::size_t n, const fs::path& path, const std::string& group,
                  const char* name) {
  if (length < n)
    throw RunError(path.string() + ": " + group + "/" + name + ": particle field has " +
                   std::to_string(length) + " entries for " + std::to_string(n) + " particles");
}

template <class P>
void check_fields(const P& p, std::size_t n, std::span<const SnapshotFieldOf<P>> fields,
                  const SnapshotInfo& info, const fs::path& path, const std::string& group) {
  for (const SnapshotFieldOf<P>& f : fields) {
    if (!f.wanted(info)) continue;
    std::visit(
        [&](auto member) {
          if constexpr (std::is_same_v<decltype(member), typename SnapshotFieldOf<P>::Derived>) {
            return;  // computed from fields the table lists
          } else {
            const auto& field = p.*member;
            if constexpr (std::is_same_v<std::decay_t<decltype(field)>, Vec3Field>) {
              for (const auto& c : field)
                check_length(c.size(), n, path, group, f.name_in(info.format));
            } else {
              check_length(field.size(), n, path, group, f.name_in(info.format));
            }
          }
        },
        f.member);
  }
}

// This rank's first n values of f in the ID order: vectors as (N, 3) rows, derived columns
// computed first.
template <class T>
Column ordered(const std::vector<T>& field, std::size_t n, const IdOrder& order) {
  return {order.apply(std::span(field).first(n)), 1};
}
Column ordered(const Vec3Field& field, std::size_t n, const IdOrder& order) {
  std::vector<double> rows(3 * order.size());
  for (int c = 0; c < 3; ++c) {
    const std::vector<double> component = order.apply(std::span(field[c]).first(n));
    for (std::size_t i = 0; i < component.size(); ++i) rows[3 * i + c] = component[i];
  }
  return {std::move(rows), 3};
}

// Collective: field f of every rank's first n particles, for this rank's run of the ID order.
template <class P>
Column sorted_column(const SnapshotFieldOf<P>& f, const P& p, std::size_t n, const IdOrder& order,
                     const SnapshotInfo& info) {
  return std::visit(
      [&](auto member) -> Column {
        if constexpr (std::is_same_v<decltype(member), typename SnapshotFieldOf<P>::Derived>)
          return ordered(member(p, n, info), n, order);
        else return ordered(p.*member, n, order);
      },
      f.member);
}

// Collective over the part's writers: its rows `rows` of the column as dataset name of its open
// group, with the unit attributes of the layout.
void write_column(Part& part, const char* name, const UnitDims& dims, const char* description,
                  const Column& column, RowRange rows, const IdOrder& order,
                  const SnapshotInfo& info) {
  const h5::Location group = part.open_group();
  const bool ids = std::holds_alternative<std::vector<std::uint64_t>>(column.values);
  const h5::Dataset dset = h5::create_dataset(group, name, ids ? H5T_STD_U64LE : H5T_IEEE_F64LE,
                                              rows.count, column.cols);
  const h5::Location where{dset.get(), group.file, group.child(name)};
  snapshot_layout(info.format).write_dataset_units(where, dims, description, info);
  const RowRange held = overlap(rows, {order.first(), order.size()});
  const std::size_t from = held.count == 0 ? 0 : (held.first - order.first()) * column.cols;
  std::visit(
      [&](const auto& values) {
        h5::write_rows(where, std::span(values).subspan(from, held.count * column.cols),
                       held.first - rows.first, column.cols, part.transfer.get());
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

void write_groups(std::vector<Part>& parts, const Ranks& ranks,
                  const std::vector<TypeGroup>& types, const SnapshotInfo& info,
                  const SnapshotWriteHook& hook) {
  for (const SnapshotGroup& g : snapshot_layout(info.format).groups) {
    step(parts, ranks, std::string("/") + g.name, hook, [&](Part& part) {
      FileCounts counts{{}, {}, static_cast<int>(parts.size())};
      for (std::size_t t = 0; t < types.size(); ++t) {
        counts.this_file[types[t].type] = part.rows[t].count;
        counts.total[types[t].type] = types[t].order.total();
      }
      const h5::Group group = h5::create_group(part.root(), g.name);
      g.fill(h5::Location{group.get(), part.temporary.string(), part.root().child(g.name)}, counts,
             info);
    });
  }
}

// Collective: the group of types[index] with the wanted fields of p's first n particles.
template <class P>
void write_type(std::vector<Part>& parts, const Ranks& ranks, const std::vector<TypeGroup>& types,
                std::size_t index, const P& p, std::size_t n,
                std::span<const SnapshotFieldOf<P>> fields, const SnapshotInfo& info,
                const SnapshotWriteHook& hook) {
  const TypeGroup& type = types[index];
  const std::string path = type.path();
  step(parts, ranks, "", hook, [&](Part& part) {
    part.group = h5::create_group(part.root(), path.substr(1));
    part.group_path = path;
  });
  for (const SnapshotFieldOf<P>& f : fields) {
    if (!f.wanted(info)) continue;
    const Column column = sorted_column(f, p, n, type.order, info);
    const char* name = f.name_in(info.format);
    step(parts, ranks, path + "/" + name, hook, [&](Part& part) {
      write_column(part, name, f.dims_for(info.gamma), f.description, column, part.rows[index],
                   type.order, info);
    });
  }
  step(parts, ranks, path, hook, [](Part& part) { part.group.close(); });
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
    part.group.close();
    part.file.close();
  }
  ranks.barrier();
  std::error_code ignored;
  if (ranks.is_root())
    for (const Part& part : parts) fs::remove(part.temporary, ignored);
}

// Collective: the groups to write, the gas's (PartType0) unless there is no gas but other types,
// then each collisionless type some rank holds.
std::vector<TypeGroup> plan_types(const Particles& p, std::size_t n,
                                  const std::array<Collisionless, 6>& by_type, const Ranks& ranks) {
  std::vector<TypeGroup> types;
  types.push_back({0, IdOrder(std::span(p.id).first(n), ranks)});
  for (int k = 1; k < 6; ++k) {
    TypeGroup g{k, IdOrder(by_type[k].id, ranks)};
    if (g.order.total() > 0) types.push_back(std::move(g));
  }
  if (types.front().order.total() == 0 && types.size() > 1) types.erase(types.begin());
  return types;
}

void write_all_types(std::vector<Part>& parts, const Ranks& ranks,
                     const std::vector<TypeGroup>& types, const Particles& p, std::size_t n,
                     const std::array<Collisionless, 6>& by_type, const SnapshotInfo& info,
                     const SnapshotWriteHook& hook) {
  for (std::size_t t = 0; t < types.size(); ++t) {
    const int k = types[t].type;
    if (k == 0)
      write_type(parts, ranks, types, t, p, n, snapshot_fields(), info, hook);
    else
      write_type(parts, ranks, types, t, by_type[k], by_type[k].size(), collisionless_fields(),
                 info, hook);
  }
}

void write_parts(const fs::path& path, const Particles& p, std::size_t n, const Collisionless& c,
                 const SnapshotInfo& info, const Ranks& ranks, int num_files,
                 const SnapshotWriteHook& hook) {
  const h5::QuietErrors quiet;
  if (num_files < 1)
    throw RunError(path.string() + ": NumFilesPerSnapshot = " + std::to_string(num_files) +
                   "; need at least 1");
  std::array<Collisionless, 6> by_type;
  for (int k = 1; k < 6; ++k) by_type[k] = c.of_type(k);
  ranks.all_or_none([&] {
    check_fields(p, n, snapshot_fields(), info, path, "/PartType0");
    for (int k = 1; k < 6; ++k)
      check_fields(by_type[k], by_type[k].size(), collisionless_fields(), info, path,
                   "/PartType" + std::to_string(k));
  });
  const std::vector<TypeGroup> types = plan_types(p, n, by_type, ranks);
  std::vector<Part> parts = plan_parts(path, types, ranks, num_files);
  ranks.all_or_none([&] {
    if (ranks.is_root())
      for (const Part& part : parts) remove_leftover_temporaries(part.final_name);
  });
  try {
    step(parts, ranks, "", hook, create_file);
    write_groups(parts, ranks, types, info, hook);
    write_all_types(parts, ranks, types, p, n, by_type, info, hook);
    step(parts, ranks, "", hook, close_and_sync);
    publish(parts, ranks);
  } catch (...) {
    abandon(parts, ranks);
    throw;
  }
}

}  // namespace

void write_snapshot(const fs::path& path, const Particles& owned, std::size_t n_owned,
                    const Collisionless& collisionless, const SnapshotInfo& info, MPI_Comm comm,
                    int num_files, const SnapshotWriteHook& after_each_object) {
  write_parts(path, owned, n_owned, collisionless, info, Ranks(comm), num_files,
              after_each_object);
}

void write_snapshot(const fs::path& path, const Particles& owned, std::size_t n_owned,
                    const SnapshotInfo& info, MPI_Comm comm, int num_files,
                    const SnapshotWriteHook& after_each_object) {
  write_parts(path, owned, n_owned, Collisionless{}, info, Ranks(comm), num_files,
              after_each_object);
}

void write_snapshot(const fs::path& path, const Particles& p, const Collisionless& collisionless,
                    const SnapshotInfo& info, const SnapshotWriteHook& after_each_object) {
  write_parts(path, p, p.size(), collisionless, info, Ranks(), 1, after_each_object);
}

void write_snapshot(const fs::path& path, const Particles& p, const SnapshotInfo& info,
                    const SnapshotWriteHook& after_each_object) {
  write_parts(path, p, p.size(), Collisionless{}, info, Ranks(), 1, after_each_object);
}

}  // namespace psph
