// Simulation's restart hooks: continuing from a restart set, and what happens at each step
// boundary (the particle-count and mass check, restart sets when due or asked for by a signal).
// Saving reads the state and never changes it, so a run that writes sets evolves bit for bit
// like one that does not. Each rank saves its whole local state: owned particles, ghosts, their
// steps and the domain's bookkeeping (domain/domain_state.hpp).
#include <fmt/format.h>

#include <cstdio>

#include "psph/app/restart_keys.hpp"
#include "psph/app/restart_log.hpp"
#include "psph/app/restart_signals.hpp"
#include "psph/app/simulation.hpp"

namespace psph {

Simulation::Simulation(const RunSetup& setup, RestartSet set, Domain& domain)
    : Simulation(setup, std::move(set.particles), set.header.total_particles,
                 std::move(set.collisionless), domain) {
  const RestartRun& r = set.run;
  time_ = r.time;
  step_ = r.step;
  snapshot_number_ = r.snapshot_number;
  next_snapshot_time_ = r.next_snapshot_time;
  particle_updates_ = r.particle_updates;
  start_totals_ = r.start;
  energy_in_ = r.energy_in;
  energy_out_ = r.energy_out;
  if (driving_) driving_->restore(set.run.driving);
  stepper_.restore(Timeline(r.segment_begin, r.segment_end), r.now, std::move(set.steps));
  c_stepper_.restore(std::move(set.collisionless_steps));
  if (pm_) pm_->restore(r.pm_begin, r.pm_end);
  continued_ = true;
  last_restart_step_ = step_;
  restore_domain(std::move(set.domain), set.tree_build);
  continue_log();
}

// On the set's rank count: the saved ghosts and halo, and the tree over them as the run had it
// (restore_tree); each rank's collisionless particles are those it saved. On another rank
// count, where every rank read every file: a slice of the collisionless particles each, then a
// new decomposition and halo as at start-up (the ghosts are whole copies of their owners'
// records either way).
void Simulation::restore_domain(std::optional<DomainState> saved, const Vec3Field& tree_build) {
  if (!saved) {
    domain_.keep_slice(c_, c_stepper_.steps_to_move());
    distribute();
    if (has_gas()) rebuild_neighbourhood(true);
    return;
  }
  if (!has_gas()) return;
  domain_.restore(std::move(*saved), p_, setup_.box);
  timers_.time("tree", [&] { restore_tree(tree_build); });
}

// The run's tree was built at some earlier step and refitted since; a build depends only on the
// positions (which particles each node holds, their order) and a refit only on the current
// arrays, so building from the saved build positions and refitting to the current ones gives
// that tree bit for bit, and with it the order of every neighbour sum. Without saved positions
// (a file written without them) the tree is built anew.
void Simulation::restore_tree(const Vec3Field& build_pos) {
  if (build_pos[0].size() != p_.size()) {
    build_tree();
    return;
  }
  tree_.build(build_pos, p_.h, p_.mass, setup_.box);
  tree_build_pos_ = build_pos;
  tree_spread_at_build_ = tree_.leaf_spread();
  tree_.refit(p_.pos, p_.h, p_.mass);
}

void Simulation::continue_log() {
  if (!domain_.is_root()) return;
  const auto file = setup_.output_dir / "conservation.txt";
  const std::vector<ConservationRow> rows = read_conservation_rows(file, step_);
  log_ = std::make_unique<ConservationLog>(file);
  for (const ConservationRow& row : rows) log_->append(row.step, row.time, row.dt, row.totals, row.exchange);
}

int Simulation::at_step_boundary(RestartSchedule& schedule) {
  const ParticleTotals now = run_totals();
  domain_.collectively([&] { check_particle_totals(start_totals_, now, step_, time_); });
  // The root rank's clock decides for all; a signal received by any rank counts for all.
  const bool due = domain_.max(domain_.is_root() && schedule.due(step_) ? 1.0 : 0.0) > 0.0;
  const int signal = static_cast<int>(domain_.max(received_stop_signal()));
  if (due || signal != 0) {
    write_restart_set();
    schedule.written();
  }
  return signal;
}

void Simulation::report_stop(int signal) const {
  if (!domain_.is_root()) return;
  fmt::print(stderr,
             "psph: stopped by {}: restart set written at step {}, time {:.9g} into {}; "
             "continue with psph -r {}\n",
             stop_signal_name(signal), step_, time_, (setup_.output_dir / "restart").string(),
             setup_.param_file);
}

RestartHeader Simulation::restart_header() const {
  RestartHeader h;
  h.code_version = PSPH_VERSION;
  h.num_ranks = domain_.num_ranks();
  h.rank = domain_.rank();
  const ParticleTotals totals = particle_totals(p_, domain_.owned(), domain_);
  h.total_particles = totals.count;
  h.total_mass = totals.mass;
  h.particles_in_file = domain_.owned();
  h.physics_keys = setup_.physics_keys;
  h.physics_checksum = keys_checksum(h.physics_keys);
  h.fields = p_.optional;
  return h;
}

RestartRun Simulation::restart_run() const {
  RestartRun r;
  r.time = time_;
  r.step = step_;
  r.snapshot_number = snapshot_number_;
  r.next_snapshot_time = next_snapshot_time_;
  r.particle_updates = particle_updates_;
  r.segment_begin = stepper_.timeline().begin();
  r.segment_end = stepper_.timeline().end();
  r.now = stepper_.now();
  r.pm_begin = pm_ ? pm_->begin() : r.now;
  r.pm_end = pm_ ? pm_->end() : r.now;
  r.box = setup_.box;
  r.start = start_totals_;
  r.energy_in = energy_in_;
  r.energy_out = energy_out_;
  if (driving_) r.driving = driving_->state();
  return r;
}

// The protocol of restart_set.hpp: every rank writes its particles, ghosts and domain state into
// restart.new/, and the root rank swaps the directories once all have finished.
void Simulation::write_restart_set() {
  const std::filesystem::path& out = setup_.output_dir;
  timers_.time("restart", [&] {
    const RestartHeader header = restart_header();
    const RestartRun run = restart_run();
    const DomainState domain = domain_.state();
    domain_.collectively([&] {
      if (domain_.is_root()) begin_restart_set(out);
    });
    domain_.collectively([&] {
      write_restart_file(restart_file_name(new_restart_dir(out), domain_.rank()), header, run, p_,
                         stepper_.steps(), 0, domain_.owned(), domain, tree_build_pos_, c_,
                         c_stepper_.steps());
    });
    domain_.collectively([&] {
      if (domain_.is_root()) commit_restart_set(out);
    });
  });
  last_restart_step_ = step_;
  if (domain_.is_root())
    fmt::print("restart set: step {}, time {:.6e} -> {}\n", step_, time_,
               (out / "restart").string());
  std::fflush(stdout);
}

}  // namespace psph
