#include "psph/app/run.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <numeric>
#include <new>
#include <optional>
#include <system_error>

#include "psph/app/gravity_config_from_params.hpp"
#include "psph/app/particle_totals.hpp"
#include "psph/app/restart_compatibility.hpp"
#include "psph/app/restart_set.hpp"
#include "psph/app/restart_signals.hpp"
#include "psph/app/run_setup.hpp"
#include "psph/app/simulation.hpp"
#include "psph/core/error.hpp"
#include "psph/domain/domain.hpp"
#include "psph/io/initial_conditions.hpp"
#include "psph/params/reader.hpp"

namespace psph {

namespace {

// Runs f(); std::bad_alloc becomes the one-line RunError "out of memory during <phase>".
template <class F>
decltype(auto) guarded(const char* phase, F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    throw RunError(fmt::format("out of memory during {}", phase));
  }
}

// Gas particles (the count of all ranks), then the collisionless particles of each type summed
// over the ranks (each holds its share). Collective.
TypeCounts type_counts(std::uint64_t gas, const Collisionless& c, const Reductions& ranks) {
  TypeCounts counts{gas};
  for (const std::uint8_t t : c.type) ++counts[t];
  for (std::size_t k = 1; k < counts.size(); ++k)
    counts[k] = static_cast<std::uint64_t>(ranks.sum(static_cast<long long>(counts[k])));
  return counts;
}

// The IC path as written, or relative to the parameter file's folder when it is not found as is.
std::string locate_ic(const params::ParamSet& params) {
  const std::filesystem::path given = params.text("InitCondFile");
  if (given.is_absolute()) return given.string();
  const auto beside = std::filesystem::path(params.source()).parent_path() / given;
  const bool here = std::filesystem::exists(given) ||
                    std::filesystem::exists(given.string() + ".hdf5");
  return here || beside.empty() ? given.string() : beside.string();
}

void create_output_dir(const params::ParamSet& params, const RunSetup& setup,
                       const Domain& domain) {
  domain.collectively([&] {
    if (!domain.is_root()) return;
    std::error_code ec;
    std::filesystem::create_directories(setup.output_dir, ec);
    if (ec)
      throw InputError(fmt::format("{}: OutputDir: cannot create '{}': {}",
                                   params.key_location("OutputDir"),
                                   setup.output_dir.string(), ec.message()));
  });
}

// On several ranks each reads its slice of the file (collectively), unless the run needs every
// gas particle on every rank before the first decomposition: gas without smoothing lengths (the
// first guess searches all neighbours), which every rank then reads whole, keeping its slice of
// the collisionless particles. On one rank, the serial reader.
InitialConditions read_ics(const params::ParamSet& params, const Domain& domain) {
  const std::string path = locate_ic(params);
  if (domain.num_ranks() == 1) return read_initial_conditions(path);
  InitialConditions ic = read_initial_conditions(path, domain.comm());
  if (ic.has_smoothing_length || ic.total_count == 0) return ic;
  InitialConditions whole = read_initial_conditions(path);
  whole.collisionless = std::move(ic.collisionless);
  return whole;
}

RunEnd evolve(Simulation& sim, const params::ParamSet& params, const RunSetup& setup,
              const Domain& domain) {
  create_output_dir(params, setup, domain);
  RestartSchedule schedule(params);
  install_stop_signal_handlers();
  return guarded("the time integration", [&] { return sim.run(schedule); });
}

RunEnd run_from_ics(const params::ParamSet& params, Domain& domain) {
  // Every rank reads and validates the same files; nothing is written before all checks pass.
  InitialConditions ic;
  RunSetup setup;
  TypeCounts counts{};
  guarded("reading the initial conditions", [&] {
    domain.collectively([&] {
      check_gravity_params(params);
      ic = read_ics(params, domain);
    });
    counts = type_counts(ic.total_count, ic.collisionless, domain);
    domain.collectively([&] {
      check_particle_types(params, counts);
      setup = make_run_setup(params, ic, domain);
      check_inside_box(ic.particles, setup.box, ic.file);
      check_inside_box(ic.collisionless, setup.box, ic.file);
    });
  });
  const std::uint64_t collisionless = std::accumulate(counts.begin() + 1, counts.end(), 0ull);
  if (domain.is_root())
    fmt::print("psph {}: {} particles ({} gas, {} collisionless) from {}, {} ranks, {} / {}\n",
               PSPH_VERSION, ic.total_count + collisionless, ic.total_count, collisionless,
               ic.file, domain.num_ranks(), params.text("SphFormulation"),
               params.text("KernelType"));
  std::optional<Simulation> sim;
  guarded("the preparation of the initial state",
          [&] { sim.emplace(setup, std::move(ic), domain); });
  return evolve(*sim, params, setup, domain);
}

// On the set's rank count each rank reads its own file (its particles, ghosts and domain
// state), whose masses are then checked summed over the ranks; otherwise every rank reads every
// file (restart_set.hpp).
RestartSet read_restart(const params::ParamSet& params, const Domain& domain, RunSetup& setup) {
  RestartSet set;
  domain.collectively([&] {
    check_gravity_params(params);
    set = read_restart_set(find_restart_set(params.text("OutputDir")), domain.rank(),
                           domain.num_ranks());
    check_restart_compatible(params, set);
  });
  // Each rank's own file holds its share of the collisionless particles; a set of another rank
  // count is read whole by every rank (counted once).
  const TypeCounts counts =
      type_counts(set.header.total_particles, set.collisionless,
                  set.domain ? static_cast<const Reductions&>(domain) : serial_reductions());
  domain.collectively([&] {
    check_particle_types(params, counts);
    setup = make_run_setup(params, set.run.box);
    check_restart_fields(set, setup.fields);
  });
  if (set.domain) {
    const double mass = particle_totals(set.particles, set.domain->owned, domain).mass;
    domain.collectively([&] { check_set_total_mass(set, mass); });
  }
  return set;
}

RunEnd run_from_restart(const params::ParamSet& params, Domain& domain) {
  RestartSet set;
  RunSetup setup;
  guarded("reading the restart set", [&] { set = read_restart(params, domain, setup); });
  if (domain.is_root())
    fmt::print("psph {}: continuing {} (written by {} ranks) at step {}, time {:.9g}: {} "
               "particles, {} ranks, {} / {}\n",
               PSPH_VERSION, set.dir.string(), set.header.num_ranks, set.run.step, set.run.time,
               set.header.total_particles, domain.num_ranks(), params.text("SphFormulation"),
               params.text("KernelType"));
  std::optional<Simulation> sim;
  guarded("the restoring of the restart set", [&] { sim.emplace(setup, std::move(set), domain); });
  return evolve(*sim, params, setup, domain);
}

}  // namespace

RunEnd run_parameter_file(const RunOptions& options, MPI_Comm comm) {
  const params::ParamSet params = guarded(
      "reading the parameter file", [&] { return params::read_param_file(options.param_file); });
  Domain domain(comm, {.imbalance_limit = params.real("DomainImbalanceLimit"),
                       .halo_margin = params.real("DomainHaloMargin"),
                       .halo_skin = params.real("DomainHaloSkin")});
  return options.restart ? run_from_restart(params, domain) : run_from_ics(params, domain);
}

}  // namespace psph
