#include "psph/app/restart_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "psph/app/restart_durability.hpp"
#include "psph/app/restart_keys.hpp"
#include "psph/core/error.hpp"
#include "psph/io/hdf5_read.hpp"
#include "psph/io/hdf5_write.hpp"

namespace psph {

namespace {

// --- writing ---

void write_int64(const h5::Location& object, const std::string& name, std::int64_t value) {
  h5::write_one_element_attribute<std::int64_t>(object, name, value);
}

void write_header(const h5::Location& root, const RestartHeader& h) {
  const h5::Group group = h5::create_group(root, "Header");
  const h5::Location at{group.get(), root.file, root.child("Header")};
  h5::write_attribute(at, "FormatVersion", std::int32_t{h.format_version});
  h5::write_string_attribute(at, "CodeVersion", h.code_version);
  h5::write_attribute(at, "NumRanks", std::int32_t{h.num_ranks});
  h5::write_attribute(at, "Rank", std::int32_t{h.rank});
  write_int64(at, "TotalParticles", static_cast<std::int64_t>(h.total_particles));
  write_int64(at, "ParticlesInFile", static_cast<std::int64_t>(h.particles_in_file));
  h5::write_attribute(at, "TotalMass", h.total_mass);
  h5::write_string_attribute(at, "PhysicsKeys", h.physics_keys);
  h5::write_string_attribute(at, "PhysicsKeysChecksum", h.physics_checksum);
  h5::write_string_attribute(at, "OptionalFields", to_text(h.fields));
}

void write_run(const h5::Location& root, const RestartRun& r) {
  const h5::Group group = h5::create_group(root, "Run");
  const h5::Location at{group.get(), root.file, root.child("Run")};
  h5::write_attribute(at, "Time", r.time);
  write_int64(at, "Step", r.step);
  h5::write_attribute(at, "SnapshotNumber", std::int32_t{r.snapshot_number});
  h5::write_attribute(at, "NextSnapshotTime", r.next_snapshot_time);
  write_int64(at, "ParticleUpdates", r.particle_updates);
  h5::write_attribute(at, "SegmentBegin", r.segment_begin);
  h5::write_attribute(at, "SegmentEnd", r.segment_end);
  write_int64(at, "TimelineTick", r.now);
  write_int64(at, "PMStepBegin", r.pm_begin);
  write_int64(at, "PMStepEnd", r.pm_end);
  h5::write_attribute(at, "BoxSize", std::span<const double>(r.box.size));
  h5::write_attribute(at, "PeriodicBox", std::int32_t{r.box.periodic ? 1 : 0});
  write_int64(at, "StartParticleCount", static_cast<std::int64_t>(r.start.count));
  h5::write_attribute(at, "StartTotalMass", r.start.mass);
  h5::write_attribute(at, "EnergyIn", r.energy_in);
  h5::write_attribute(at, "EnergyOut", r.energy_out);
  if (r.driving.empty()) return;
  std::vector<std::uint64_t> words((r.driving.size() + 7) / 8, 0);
  std::memcpy(words.data(), r.driving.data(), r.driving.size());
  h5::write_dataset(at, "DrivingState", words, 1);
  write_int64(at, "DrivingStateBytes", static_cast<std::int64_t>(r.driving.size()));
}

template <class T>
std::vector<std::uint64_t> as_unsigned(const std::vector<T>& values, std::size_t begin,
                                       std::size_t end) {
  return {values.begin() + static_cast<std::ptrdiff_t>(begin),
          values.begin() + static_cast<std::ptrdiff_t>(end)};
}

// Rows [begin, end) of every field p (Particles or Collisionless) holds as datasets of
// group_name: float64, or uint64 for the integer fields.
template <class P>
void write_particles(const h5::Location& root, const char* group_name, const P& p,
                     std::size_t begin, std::size_t end) {
  const h5::Group group = h5::create_group(root, group_name);
  const h5::Location at{group.get(), root.file, root.child(group_name)};
  const std::vector<const char*> names = held_field_names(p);
  std::size_t k = 0;
  p.for_each_field([&](const auto& field) {
    const std::string name = names[k++];
    using T = typename std::decay_t<decltype(field)>::value_type;
    if constexpr (std::is_same_v<T, double>)
      h5::write_dataset(at, name, std::span(field).subspan(begin, end - begin), 1);
    else
      h5::write_dataset(at, name, std::span<const std::uint64_t>(as_unsigned(field, begin, end)),
                        1);
  });
}

void write_steps(const h5::Location& root, const char* group_name, const ParticleSteps& s,
                 std::size_t begin, std::size_t end) {
  const h5::Group group = h5::create_group(root, group_name);
  const h5::Location at{group.get(), root.file, root.child(group_name)};
  const auto write = [&](const char* name, const std::vector<std::uint64_t>& values) {
    h5::write_dataset(at, name, std::span<const std::uint64_t>(values), 1);
  };
  write("TimeBin", as_unsigned(s.bin, begin, end));
  write("StepBegin", as_unsigned(s.begin, begin, end));
  write("StepEnd", as_unsigned(s.end, begin, end));
}

void write_doubles(const h5::Location& at, const char* name, const std::vector<double>& values) {
  h5::write_dataset(at, name, std::span<const double>(values), 1);
}

void write_domain(const h5::Location& root, const DomainState& d) {
  const h5::Group group = h5::create_group(root, "Domain");
  const h5::Location at{group.get(), root.file, root.child("Domain")};
  const HaloState& h = d.halo;
  write_int64(at, "GhostsInFile", static_cast<std::int64_t>(h.ghosts));
  h5::write_attribute(at, "HaloMargin", d.halo_margin);
  h5::write_attribute(at, "HaloBuilt", std::int32_t{h.built ? 1 : 0});
  h5::write_attribute(at, "HaloCoverage", h.coverage);
  h5::write_attribute(at, "HaloSkin", h.skin);
  write_doubles(at, "HAtBuild", h.h_at_build);
  for (int a = 0; a < 3; ++a)
    write_doubles(at, fmt::format("PosAtBuild.{}", "xyz"[a]).c_str(), h.pos_at_build[a]);
  std::vector<std::uint64_t> counts, lists;
  for (const auto& list : h.send) {
    counts.push_back(list.size());
    lists.insert(lists.end(), list.begin(), list.end());
  }
  h5::write_dataset(at, "SendCounts", std::span<const std::uint64_t>(counts), 1);
  h5::write_dataset(at, "SendLists", std::span<const std::uint64_t>(lists), 1);
  const std::vector<std::uint64_t> received(h.recv_counts.begin(), h.recv_counts.end());
  h5::write_dataset(at, "RecvCounts", std::span<const std::uint64_t>(received), 1);
}

// --- reading ---

[[noreturn]] void fail(const std::string& file, const std::string& object, const std::string& what) {
  throw InputError(file + ": " + object + ": " + what);
}

// An attribute holding exactly one integer, read without conversion through double.
std::int64_t read_int64(const h5::Location& object, const std::string& name) {
  const std::string where = object.attribute(name);
  if (!h5::has_attribute(object, name)) fail(object.file, where, "missing");
  const h5::Attribute attr(H5Aopen(object.id, name.c_str(), H5P_DEFAULT));
  const h5::Datatype type(H5Aget_type(attr.get()));
  const h5::Dataspace space(H5Aget_space(attr.get()));
  if (!attr.valid() || H5Tget_class(type.get()) != H5T_INTEGER ||
      H5Sget_simple_extent_npoints(space.get()) != 1)
    fail(object.file, where, "not one integer");
  std::int64_t value = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_INT64, &value) < 0)
    fail(object.file, where, "read failed" + h5::error_detail());
  return value;
}

std::int64_t read_in_range(const h5::Location& object, const std::string& name, std::int64_t lo,
                           std::int64_t hi) {
  const std::int64_t value = read_int64(object, name);
  if (value < lo || value > hi)
    fail(object.file, object.attribute(name), fmt::format("{} outside [{}, {}]", value, lo, hi));
  return value;
}

double read_double(const h5::Location& object, const std::string& name) {
  const std::vector<double> values = h5::read_attribute(object, name);
  if (values.size() != 1 || !std::isfinite(values[0]))
    fail(object.file, object.attribute(name), "not one finite number");
  return values[0];
}

std::string read_string(const h5::Location& object, const std::string& name) {
  const std::string where = object.attribute(name);
  if (!h5::has_attribute(object, name)) fail(object.file, where, "missing");
  const h5::Attribute attr(H5Aopen(object.id, name.c_str(), H5P_DEFAULT));
  const h5::Datatype type(H5Aget_type(attr.get()));
  const h5::Dataspace space(H5Aget_space(attr.get()));
  if (!attr.valid() || H5Tget_class(type.get()) != H5T_STRING ||
      H5Tis_variable_str(type.get()) != 0 || H5Sget_simple_extent_npoints(space.get()) != 1)
    fail(object.file, where, "not a fixed-length string");
  std::string text(H5Tget_size(type.get()), '\0');
  if (H5Aread(attr.get(), type.get(), text.data()) < 0)
    fail(object.file, where, "read failed" + h5::error_detail());
  text.resize(std::min(text.find('\0'), text.size()));
  return text;
}

RestartHeader read_header(const h5::Location& root) {
  const h5::Group group = h5::open_group(root, "Header");
  const h5::Location at{group.get(), root.file, root.child("Header")};
  RestartHeader h;
  h.format_version = static_cast<int>(read_in_range(at, "FormatVersion", 0, 1 << 30));
  if (h.format_version != restart_format_version)
    fail(at.file, at.attribute("FormatVersion"),
         fmt::format("restart format {}, but psph {} reads format {} only", h.format_version,
                     PSPH_VERSION, restart_format_version));
  h.code_version = read_string(at, "CodeVersion");
  h.num_ranks = static_cast<int>(read_in_range(at, "NumRanks", 1, std::numeric_limits<int>::max()));
  h.rank = static_cast<int>(read_in_range(at, "Rank", 0, h.num_ranks - 1));
  // Far beyond any run, and below what std::vector can even be asked for (length_error).
  constexpr std::int64_t max_count = std::int64_t{1} << 48;
  h.total_particles = read_in_range(at, "TotalParticles", 0, max_count);
  h.particles_in_file =
      read_in_range(at, "ParticlesInFile", 0, static_cast<std::int64_t>(h.total_particles));
  h.total_mass = read_double(at, "TotalMass");
  h.physics_keys = read_string(at, "PhysicsKeys");
  h.physics_checksum = read_string(at, "PhysicsKeysChecksum");
  if (keys_checksum(h.physics_keys) != h.physics_checksum)
    fail(at.file, at.attribute("PhysicsKeysChecksum"), "does not match PhysicsKeys (corrupt)");
  const std::string fields = read_string(at, "OptionalFields");
  const std::optional<OptionalFields> known = optional_fields_from_text(fields);
  if (!known)
    fail(at.file, at.attribute("OptionalFields"), "'" + fields + "' names an unknown field set");
  h.fields = *known;
  return h;
}

Box read_box(const h5::Location& at) {
  Box box;
  const std::vector<double> size = h5::read_attribute(at, "BoxSize");
  if (size.size() != 3 || !std::all_of(size.begin(), size.end(), [](double L) {
        return std::isfinite(L) && L > 0.0;
      }))
    fail(at.file, at.attribute("BoxSize"), "not three finite sizes > 0");
  std::copy(size.begin(), size.end(), box.size.begin());
  box.periodic = read_in_range(at, "PeriodicBox", 0, 1) == 1;
  return box;
}

RestartRun read_run(const h5::Location& root) {
  const h5::Group group = h5::open_group(root, "Run");
  const h5::Location at{group.get(), root.file, root.child("Run")};
  constexpr std::int64_t big = std::numeric_limits<std::int64_t>::max();
  RestartRun r;
  r.time = read_double(at, "Time");
  r.step = read_in_range(at, "Step", 0, big);
  r.snapshot_number =
      static_cast<int>(read_in_range(at, "SnapshotNumber", 0, std::numeric_limits<int>::max()));
  r.next_snapshot_time = read_double(at, "NextSnapshotTime");
  r.particle_updates = read_in_range(at, "ParticleUpdates", 0, big);
  r.segment_begin = read_double(at, "SegmentBegin");
  r.segment_end = read_double(at, "SegmentEnd");
  r.now = read_in_range(at, "TimelineTick", 0, Timeline::ticks);
  r.pm_begin = read_in_range(at, "PMStepBegin", 0, Timeline::ticks);
  r.pm_end = read_in_range(at, "PMStepEnd", r.pm_begin, Timeline::ticks);
  r.box = read_box(at);
  r.start.count = read_in_range(at, "StartParticleCount", 0, big);
  r.start.mass = read_double(at, "StartTotalMass");
  r.energy_in = read_double(at, "EnergyIn");
  r.energy_out = read_double(at, "EnergyOut");
  if (!h5::has_member(at, "DrivingState")) return r;
  const std::vector<std::uint64_t> words = h5::read_unsigned(at, "DrivingState");
  const auto bytes = static_cast<std::size_t>(
      read_in_range(at, "DrivingStateBytes", 0, static_cast<std::int64_t>(8 * words.size())));
  r.driving.resize(bytes);
  std::memcpy(r.driving.data(), words.data(), bytes);
  return r;
}

// A rank-1 dataset of exactly n rows.
template <class T>
std::vector<T> read_column(const h5::Location& group, const std::string& name, std::size_t n) {
  std::vector<T> values;
  hsize_t cols = 1;
  if constexpr (std::is_same_v<T, double>) {
    h5::Table table = h5::read_table(group, name);
    values = std::move(table.values);
    cols = table.cols;
  } else {
    const std::vector<std::uint64_t> u = h5::read_unsigned(group, name);
    values.assign(u.begin(), u.end());
  }
  if (cols != 1 || values.size() != n)
    fail(group.file, group.child(name),
         fmt::format("{} values, expected {} (ParticlesInFile)", values.size(), n));
  return values;
}

// Rows [offset, offset + n) of s; every step must lie on the timeline.
void read_steps(const h5::Location& root, const char* group_name, ParticleSteps& s,
                std::size_t offset, std::size_t n) {
  const h5::Group group = h5::open_group(root, group_name);
  const h5::Location at{group.get(), root.file, root.child(group_name)};
  const auto bin = read_column<std::uint64_t>(at, "TimeBin", n);
  const auto begin = read_column<std::uint64_t>(at, "StepBegin", n);
  const auto end = read_column<std::uint64_t>(at, "StepEnd", n);
  constexpr auto ticks = static_cast<std::uint64_t>(Timeline::ticks);
  for (std::size_t k = 0; k < n; ++k) {
    if (bin[k] > Timeline::max_bin || begin[k] > end[k] || end[k] > ticks)
      fail(at.file, at.path, fmt::format("row {}: step [{}, {}] of bin {} is not on the timeline",
                                         k, begin[k], end[k], bin[k]));
    s.bin[offset + k] = static_cast<int>(bin[k]);
    s.begin[offset + k] = static_cast<Tick>(begin[k]);
    s.end[offset + k] = static_cast<Tick>(end[k]);
  }
}

// Rows [offset, offset + n) of every field p holds from the datasets of group_name.
template <class P>
void read_particles(const h5::Location& root, const char* group_name, P& p, std::size_t offset,
                    std::size_t n) {
  const h5::Group group = h5::open_group(root, group_name);
  const h5::Location at{group.get(), root.file, root.child(group_name)};
  const std::vector<const char*> names = held_field_names(p);
  std::size_t k = 0;
  p.for_each_field([&](auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    const std::vector<T> values = read_column<T>(at, names[k++], n);
    std::copy(values.begin(), values.end(), field.begin() + static_cast<std::ptrdiff_t>(offset));
  });
}

// The collisionless particles and their steps, appended to c (made to hold `fields`) and steps;
// their types must be 1-5. None (a gas-only run's file): nothing to read.
void read_collisionless(const h5::Location& root, OptionalFields fields, Collisionless& c,
                        ParticleSteps& steps) {
  const h5::Group group = h5::open_group(root, "Collisionless");
  const h5::Location at{group.get(), root.file, root.child("Collisionless")};
  const std::size_t n = h5::rows_of(at, "id"), offset = c.size();
  hold_optional_fields(c, fields);
  if (n == 0) return;
  c.resize(offset + n);
  steps.resize(offset + n);
  read_particles(root, "Collisionless", c, offset, n);
  read_steps(root, "CollisionlessSteps", steps, offset, n);
  for (std::size_t k = offset; k < c.size(); ++k)
    if (c.type[k] < 1 || c.type[k] > 5)
      fail(at.file, at.child("type"), fmt::format("row {}: type {} is not 1-5", k - offset,
                                                  int{c.type[k]}));
}

// Send lists of `ranks` destinations into owned indices [0, owned); ghosts from `ranks` sources
// adding up to `ghosts`. Empty when the halo was never built (one rank).
void read_halo_lists(const h5::Location& at, HaloState& h, std::size_t owned, int ranks) {
  const std::size_t r = h.built ? static_cast<std::size_t>(ranks) : 0;
  const auto counts = read_column<std::uint64_t>(at, "SendCounts", r);
  std::uint64_t total = 0;
  for (const std::uint64_t c : counts) total += std::min<std::uint64_t>(c, std::uint64_t{1} << 48);
  const auto lists = read_column<std::uint64_t>(at, "SendLists", total);
  if (std::any_of(lists.begin(), lists.end(), [&](std::uint64_t i) { return i >= owned; }))
    fail(at.file, at.child("SendLists"), fmt::format("an index beyond the {} owned particles",
                                                     owned));
  auto next = lists.begin();
  for (const std::uint64_t c : counts) {
    h.send.emplace_back(next, next + static_cast<std::ptrdiff_t>(c));
    next += static_cast<std::ptrdiff_t>(c);
  }
  const auto received = read_column<std::uint64_t>(at, "RecvCounts", r);
  std::uint64_t sum = 0;
  for (const std::uint64_t c : received) sum += std::min<std::uint64_t>(c, h.ghosts + 1);
  if (sum != h.ghosts)
    fail(at.file, at.child("RecvCounts"), fmt::format("not summing to GhostsInFile {}", h.ghosts));
  h.recv_counts.assign(received.begin(), received.end());
}

DomainState read_domain(const h5::Location& root, std::size_t owned, int ranks) {
  const h5::Group group = h5::open_group(root, "Domain");
  const h5::Location at{group.get(), root.file, root.child("Domain")};
  DomainState d;
  HaloState& h = d.halo;
  d.owned = owned;
  d.halo_margin = read_double(at, "HaloMargin");
  if (!(d.halo_margin > 0.0)) fail(at.file, at.attribute("HaloMargin"), "not positive");
  h.built = read_in_range(at, "HaloBuilt", 0, 1) == 1;
  h.owned = h.built ? owned : 0;
  h.ghosts = read_in_range(at, "GhostsInFile", 0, h.built ? std::int64_t{1} << 48 : 0);
  h.coverage = read_double(at, "HaloCoverage");
  h.skin = read_double(at, "HaloSkin");
  h.h_at_build = read_column<double>(at, "HAtBuild", h.owned);
  for (int a = 0; a < 3; ++a)
    h.pos_at_build[a] = read_column<double>(at, fmt::format("PosAtBuild.{}", "xyz"[a]), h.owned);
  read_halo_lists(at, h, owned, ranks);
  return d;
}

void write_tree_build(const h5::Location& root, const Vec3Field& pos, std::size_t begin,
                      std::size_t end) {
  const h5::Group group = h5::create_group(root, "Tree");
  const h5::Location at{group.get(), root.file, root.child("Tree")};
  for (int a = 0; a < 3; ++a) {
    const std::span<const double> rows(pos[a]);
    h5::write_dataset(at, fmt::format("PosAtBuild.{}", "xyz"[a]),
                      rows.empty() ? rows : rows.subspan(begin, end - begin), 1);
  }
}

}  // namespace

void write_restart_file(const std::filesystem::path& path, const RestartHeader& header,
                        const RestartRun& run, const Particles& p, const ParticleSteps& steps,
                        std::size_t begin, std::size_t end, const DomainState& domain,
                        const Vec3Field& tree_build, const Collisionless& c,
                        const ParticleSteps& c_steps) {
  const bool c_differs = c.size() > 0 && c.optional.long_range != header.fields.long_range;
  if (p.optional != header.fields || c_differs)
    throw std::logic_error("write_restart_file: the particles hold other fields than its header");
  const h5::QuietErrors quiet;
  h5::File handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!handle.valid()) throw RunError(path.string() + ": cannot create file" + h5::error_detail());
  const h5::Location root{handle.get(), path.string(), "/"};
  write_header(root, header);
  write_run(root, run);
  write_particles(root, "Particles", p, begin, end);
  write_steps(root, "Steps", steps, begin, end);
  const std::size_t ghosts_end = end + domain.halo.ghosts;
  write_particles(root, "Ghosts", p, end, ghosts_end);
  write_steps(root, "GhostSteps", steps, end, ghosts_end);
  write_domain(root, domain);
  write_tree_build(root, tree_build, begin, ghosts_end);
  write_particles(root, "Collisionless", c, 0, c.size());
  write_steps(root, "CollisionlessSteps", c_steps, 0, c.size());
  if (!handle.close()) throw RunError(path.string() + ": closing failed" + h5::error_detail());
  sync_to_disk(path);
}

RestartFileReader::RestartFileReader(const std::filesystem::path& path) : file_(path.string()) {
  const h5::QuietErrors quiet;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(file_ + ": missing");
  if (H5Fis_hdf5(file_.c_str()) <= 0) throw InputError(file_ + ": not an HDF5 restart file");
  handle_ = h5::File(H5Fopen(file_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!handle_.valid())
    throw InputError(file_ + ": cannot open (truncated or corrupt)" + h5::error_detail());
  const h5::Location root{handle_.get(), file_, "/"};
  header_ = read_header(root);
  run_ = read_run(root);
  const h5::Group group = h5::open_group(root, "Particles");
  const h5::Location at{group.get(), file_, root.child("Particles")};
  if (h5::rows_of(at, "id") != header_.particles_in_file)
    fail(file_, at.child("id"), fmt::format("{} rows, but ParticlesInFile is {}",
                                            h5::rows_of(at, "id"), header_.particles_in_file));
}

void RestartFileReader::read_into(Particles& p, ParticleSteps& steps, std::size_t offset) const {
  const h5::QuietErrors quiet;
  const std::size_t n = header_.particles_in_file;
  if (offset + n > p.size() || offset + n > steps.size())
    throw std::logic_error("RestartFileReader::read_into: the arrays are too short");
  hold_optional_fields(p, header_.fields);
  const h5::Location root{handle_.get(), file_, "/"};
  read_particles(root, "Particles", p, offset, n);
  read_steps(root, "Steps", steps, offset, n);
}

DomainState RestartFileReader::read_local(Particles& p, ParticleSteps& steps) const {
  const h5::QuietErrors quiet;
  const h5::Location root{handle_.get(), file_, "/"};
  const std::size_t n = header_.particles_in_file;
  DomainState domain = read_domain(root, n, header_.num_ranks);
  const h5::Group ghosts = h5::open_group(root, "Ghosts");
  const h5::Location at{ghosts.get(), file_, root.child("Ghosts")};
  if (h5::rows_of(at, "id") != domain.halo.ghosts)  // before anything is allocated for them
    fail(file_, at.child("id"), fmt::format("{} rows, but /Domain GhostsInFile is {}",
                                            h5::rows_of(at, "id"), domain.halo.ghosts));
  const std::size_t all = n + domain.halo.ghosts;
  hold_optional_fields(p, header_.fields);
  p.resize(all);
  steps.resize(all);
  read_particles(root, "Particles", p, 0, n);
  read_steps(root, "Steps", steps, 0, n);
  read_particles(root, "Ghosts", p, n, domain.halo.ghosts);
  read_steps(root, "GhostSteps", steps, n, domain.halo.ghosts);
  return domain;
}

void RestartFileReader::append_collisionless(Collisionless& c, ParticleSteps& steps) const {
  const h5::QuietErrors quiet;
  read_collisionless(h5::Location{handle_.get(), file_, "/"}, header_.fields, c, steps);
}

Vec3Field RestartFileReader::read_tree_build(std::size_t rows) const {
  const h5::QuietErrors quiet;
  const h5::Location root{handle_.get(), file_, "/"};
  const h5::Group group = h5::open_group(root, "Tree");
  const h5::Location at{group.get(), file_, root.child("Tree")};
  const std::size_t saved = h5::rows_of(at, "PosAtBuild.x") == 0 ? 0 : rows;
  Vec3Field pos;
  for (int a = 0; a < 3; ++a)
    pos[a] = read_column<double>(at, fmt::format("PosAtBuild.{}", "xyz"[a]), saved);
  return pos;
}

}  // namespace psph
