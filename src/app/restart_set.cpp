#include "psph/app/restart_set.hpp"

#include <fmt/format.h>

#include <string>
#include <system_error>

#include "psph/app/particle_totals.hpp"
#include "psph/app/restart_durability.hpp"
#include "psph/core/error.hpp"

namespace psph {

namespace fs = std::filesystem;

namespace {

fs::path current_dir(const fs::path& output_dir) { return output_dir / "restart"; }
fs::path old_dir(const fs::path& output_dir) { return output_dir / "restart.old"; }

void check(const std::error_code& ec, const fs::path& path, const char* what) {
  if (ec) throw RunError(fmt::format("{}: cannot {}: {}", path.string(), what, ec.message()));
}

void remove_tree(const fs::path& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  check(ec, dir, "remove");
}

void rename_dir(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec)
    throw RunError(fmt::format("{}: cannot rename to {}: {}", from.string(), to.string(),
                               ec.message()));
}

// file belongs to the set whose restart.0 gave `set`, and is its file number rank.
void check_same_set(const RestartSet& set, const RestartFileReader& file, int rank,
                    const fs::path& name) {
  const RestartHeader& a = set.header;
  const RestartHeader& b = file.header();
  const char* differs = b.num_ranks != a.num_ranks                ? "NumRanks"
                        : b.total_particles != a.total_particles  ? "TotalParticles"
                        : b.total_mass != a.total_mass            ? "TotalMass"
                        : b.physics_checksum != a.physics_checksum ? "PhysicsKeysChecksum"
                        : b.fields != a.fields                    ? "OptionalFields"
                        : file.run().step != set.run.step         ? "Step"
                        : file.run().time != set.run.time         ? "Time"
                                                                  : nullptr;
  if (differs)
    throw InputError(fmt::format("{}: from another restart set than {} ({} differs)",
                                 name.string(), restart_file_name(set.dir, 0).string(), differs));
  if (b.rank != rank)
    throw InputError(fmt::format("{}: /Header attribute Rank: {}, expected {}", name.string(),
                                 b.rank, rank));
}

}  // namespace

fs::path new_restart_dir(const fs::path& output_dir) { return output_dir / "restart.new"; }

fs::path restart_file_name(const fs::path& set_dir, int rank) {
  return set_dir / fmt::format("restart.{}", rank);
}

void begin_restart_set(const fs::path& output_dir) {
  const fs::path fresh = new_restart_dir(output_dir);
  remove_tree(fresh);
  std::error_code ec;
  fs::create_directories(fresh, ec);
  check(ec, fresh, "create the directory");
}

void commit_restart_set(const fs::path& output_dir) {
  const fs::path fresh = new_restart_dir(output_dir), current = current_dir(output_dir),
                 old = old_dir(output_dir);
  sync_to_disk(fresh);
  std::error_code ec;
  if (fs::exists(current, ec)) {
    remove_tree(old);
    rename_dir(current, old);
    sync_to_disk(output_dir);
  }
  rename_dir(fresh, current);
  sync_to_disk(output_dir);
  remove_tree(old);
  sync_to_disk(output_dir);
}

fs::path find_restart_set(const fs::path& output_dir) {
  std::error_code ec;
  for (const fs::path& dir : {current_dir(output_dir), old_dir(output_dir)})
    if (fs::is_directory(dir, ec)) return dir;
  throw InputError(fmt::format("{}: no restart set to continue from (nor {})",
                               current_dir(output_dir).string(), old_dir(output_dir).string()));
}

namespace {

// Header and run of restart.0, every file's header checked against them (headers first, so that
// nothing is allocated for a set whose files do not fit together).
RestartSet read_headers(const fs::path& dir) {
  RestartSet set;
  set.dir = dir;
  {
    const RestartFileReader first(restart_file_name(dir, 0));
    set.header = first.header();
    set.run = first.run();
  }
  std::size_t total = 0;
  for (int rank = 0; rank < set.header.num_ranks; ++rank) {
    const fs::path name = restart_file_name(dir, rank);
    std::error_code ec;
    if (!fs::exists(name, ec))
      throw InputError(fmt::format("{}: missing: the set has {} files (NumRanks of restart.0)",
                                   name.string(), set.header.num_ranks));
    const RestartFileReader file(name);
    check_same_set(set, file, rank, name);
    total += file.header().particles_in_file;
  }
  if (total != set.header.total_particles)
    throw InputError(fmt::format("{}: the files hold {} particles, but TotalParticles is {}",
                                 dir.string(), total, set.header.total_particles));
  return set;
}

}  // namespace

RestartSet read_restart_set(const fs::path& dir) {
  RestartSet set = read_headers(dir);
  set.particles.resize(set.header.total_particles);
  set.steps.resize(set.header.total_particles);
  std::size_t offset = 0;
  for (int rank = 0; rank < set.header.num_ranks; ++rank) {
    const RestartFileReader file(restart_file_name(dir, rank));
    file.read_into(set.particles, set.steps, offset);
    file.append_collisionless(set.collisionless, set.collisionless_steps);
    offset += file.header().particles_in_file;
  }
  check_set_total_mass(set, particle_totals(set.particles).mass);
  return set;
}

RestartSet read_restart_set(const fs::path& dir, int rank, int ranks) {
  RestartSet set = read_headers(dir);
  if (set.header.num_ranks != ranks) return read_restart_set(dir);
  const RestartFileReader file(restart_file_name(dir, rank));
  set.domain = file.read_local(set.particles, set.steps);
  set.tree_build = file.read_tree_build(set.particles.size());
  file.append_collisionless(set.collisionless, set.collisionless_steps);
  return set;
}

void check_set_total_mass(const RestartSet& set, double mass) {
  if (!same_total_mass(mass, set.header.total_mass))
    throw InputError(fmt::format("{}: the particle masses sum to {:.17g}, but TotalMass is {:.17g}",
                                 set.dir.string(), mass, set.header.total_mass));
}

}  // namespace psph
