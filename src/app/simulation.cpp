#include "psph/app/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>

#include "psph/analysis/spectra_output.hpp"
#include "psph/app/collisionless_totals.hpp"
#include "psph/app/state_check.hpp"
#include "psph/core/index_range.hpp"
#include "psph/hydro/energy_injection.hpp"
#include "psph/hydro/formulation.hpp"
#include "psph/hydro/thermal_state.hpp"
#include "psph/hydro/viscosity_alpha.hpp"
#include "psph/io/snapshot_writer.hpp"
#include "psph/tree/smoothing_length_guess.hpp"

namespace psph {

namespace {
// The tree is refitted to the drifted particles every step and rebuilt from scratch (with the
// owned particles re-sorted into its order) once the leaves' boxes have grown too much since the
// last build (Octree::leaf_spread): refits keep every query exact, only slower as the leaves'
// boxes overlap. A walk visits the leaves whose box widened by h holds the query point: with
// leaves of 64 particles (half extent ~2 spacings) and h of 32-64 neighbours (~2-2.5 spacings),
// a spread grown by a fraction g makes the walks ~1.5 g dearer. A rebuild costs ~5% of a step
// with every particle active (Sedov, 250,047 particles: 0.44 s against 7.9 s), so for a step
// with a fraction f of the particles active it pays once 1.5 g f > 0.05: g > 0.03 / f, and
// never later than g = 0.25.
double rebuild_spread(double active_fraction) {
  return 1.0 + std::min(0.25, 0.03 / std::max(active_fraction, 1e-300));
}

// TimeBegin + n TimeBetSnapshot for the next snapshot number n; if a restart changed
// TimeBetSnapshot so that this is not after now, the first time of that form after now.
double next_output_time(const RunSetup& s, int n, double now) {
  const double dt = s.time_between_snapshots;
  if (dt <= 0.0) return s.time_max;
  if (s.time_begin + n * dt > now) return s.time_begin + n * dt;
  const double k = std::floor((now - s.time_begin) / dt) + 1.0;  // may round to now itself
  return s.time_begin + k * dt > now ? s.time_begin + k * dt : s.time_begin + (k + 1.0) * dt;
}

// The PM step's criteria (timestep/long_range_stepper.hpp) from the run's settings.
LongRangeStepConfig long_range_config(const RunSetup& s) {
  const double side = s.box.size[0];
  return {.accuracy = s.timestep.accuracy,
          .split_scale = gravity::force_split(s.gravity.tree_pm, side).split_scale,
          .displacement = s.gravity.tree_pm.max_rms_displacement,
          .g = s.gravity.options.g,
          .volume = side * side * side,
          .max_dt = s.timestep.max_dt,
          .min_dt = s.timestep.min_dt};
}

}  // namespace

Simulation::Simulation(const RunSetup& setup, Particles particles, std::size_t total,
                       Collisionless c, Domain& domain)
    : setup_(setup), domain_(domain),
      p_(std::move(particles)),
      stepper_(setup.timestep, setup.hydro, setup.box, p_.size(), domain),
      c_(std::move(c)),
      c_stepper_(setup.timestep, setup.gravity.softening, setup.box, c_.size()),
      hydro_(make_hydro_solver(setup.hydro)),
      total_particles_(total) {
  hold_optional_fields(p_, setup.fields);
  hold_optional_fields(c_, setup.fields);
  if (setup.driving.on()) driving_.emplace(setup.driving, setup.box, setup.time_begin);
  if (setup.gravity.on) gravity_.emplace(setup.gravity, setup.box, domain.ranks());
  if (setup.gravity.on && setup.box.periodic) pm_.emplace(long_range_config(setup), domain);
}

Simulation::Simulation(const RunSetup& setup, InitialConditions ic, Domain& domain)
    : Simulation(setup, std::move(ic.particles), ic.total_count, std::move(ic.collisionless),
                 domain) {
  time_ = next_snapshot_time_ = setup.time_begin;
  prepare(ic.has_smoothing_length, ic.thermal);
  start_totals_ = run_totals();
}

std::vector<std::uint32_t> Simulation::owned_all() const { return first_indices(domain_.owned()); }

// What check_particle_totals compares at every step boundary with the start of the run.
ParticleTotals Simulation::run_totals() const {
  const ParticleTotals gas = particle_totals(p_, domain_.owned(), domain_);
  const ParticleTotals collisionless = particle_totals(c_, domain_);
  return {gas.count + collisionless.count, gas.mass + collisionless.mass};
}

std::vector<std::uint32_t> Simulation::collisionless_all() const { return first_indices(c_.size()); }

// The limiter's bins and signal velocities of the owned particles reach the ghosts; only the
// active particles' differ from the values the ghosts already hold (their owners' step state),
// so only theirs are sent.
GhostSteps Simulation::ghost_steps(const std::vector<std::uint32_t>& active) {
  auto flags = std::make_shared<std::vector<std::uint8_t>>(domain_.owned(), 0);
  for (const std::uint32_t i : active) (*flags)[i] = 1;
  return {.owned = domain_.owned(),
          .share = [this, flags](std::vector<int>& v) { domain_.update_ghosts<int>({&v}, *flags); },
          .share_real = [this, flags](std::vector<double>& v) {
            domain_.update_ghosts<double>({&v}, *flags);
          },
          .active = {}};
}

// Work of each owned particle per unit time: its neighbours times its updates per unit time.
std::vector<double> Simulation::work_per_particle() const {
  const ParticleSteps& steps = stepper_.steps();
  std::vector<double> work(domain_.owned());
  for (std::size_t i = 0; i < work.size(); ++i)
    work[i] = std::ldexp(std::max(p_.num_ngb[i], 1.0), -steps.bin[i]);
  return work;
}

// Work of each collisionless particle per unit time, in the gas's units (neighbour interactions):
// its updates per unit time times half a gas particle's DesNumNgb. An update of one is a gravity
// walk alone; in the ci Evrard runs (docs/gravity.md, "In the run loop", Cost) the gravity phase
// took 32% of the wall time and the hydro phases with the steps the other 68%, so a walk costs
// about half of what num_ngb measures for a gas particle.
std::vector<double> Simulation::collisionless_work() const {
  const ParticleSteps& steps = c_stepper_.steps();
  std::vector<double> work(c_.size());
  for (std::size_t k = 0; k < work.size(); ++k)
    work[k] = std::ldexp(0.5 * setup_.hydro.num_ngb, -steps.bin[k]);
  return work;
}

// The collisionless particles for the domain layer to move, with their cost (empty: count).
CollisionlessShare Simulation::collisionless_share(std::span<const double> cost) {
  return {.particles = &c_, .steps = &c_stepper_.steps_to_move(), .cost = cost};
}

// Sorts the particles (no ghosts) into the order of a tree built over them; the tree stays
// valid. On one rank this is the whole tree build of the step.
void Simulation::sort_owned_in_tree_order() {
  tree_.build(p_.pos, p_.h, p_.mass, setup_.box);
  p_.permute(tree_.order());
  stepper_.permute(tree_.order());
  tree_.relabel_in_tree_order();
  record_tree_build();
}

// The octree over owned particles and ghosts, from scratch at their current positions.
void Simulation::build_tree() {
  tree_.build(p_.pos, p_.h, p_.mass, setup_.box);
  record_tree_build();
}

// What a refitted tree depends on besides the current particles: the positions it was built
// from (saved in restart sets, so that a continued run refits the same tree) and its spread then.
void Simulation::record_tree_build() {
  tree_build_pos_ = p_.pos;
  tree_spread_at_build_ = tree_.leaf_spread();
}

// After the drift: the tree refitted to the particles' new positions and h; true on every rank
// if on some rank its leaves have spread so far since the build that a rebuild pays for the
// step's active particles (rebuild_spread).
bool Simulation::refit_tree() {
  double spread = 0.0;
  timers_.time("tree", [&] {
    tree_.refit(p_.pos, p_.h, p_.mass);
    spread = tree_.leaf_spread() / std::max(tree_spread_at_build_, 1e-300);
  });
  const double active = domain_.sum(static_cast<double>(stepper_.active(domain_.owned()).size()));
  const double fraction = active / static_cast<double>(std::max<std::size_t>(total_particles_, 1));
  return domain_.max(spread) > rebuild_spread(fraction);
}

// Ghosts of the current positions and h, then the tree over owned particles and ghosts.
void Simulation::rebuild_neighbourhood(bool reorder) {
  timers_.time("tree", [&] {
    if (reorder) sort_owned_in_tree_order();
  });
  timers_.time("halo", [&] { domain_.build_halo(p_, stepper_.steps_to_move(), setup_.box); });
  if (reorder && domain_.ghosts() == 0) return;
  timers_.time("tree", [&] { build_tree(); });
}

// At a step boundary: a new decomposition if the work is out of balance; a new halo after it,
// when the owned particles are re-sorted, or once the drift has moved them beyond the halo's
// skin; otherwise the ghosts, drifted like their owners, are kept, and so is the tree refitted
// to them (on one rank: the tree only).
void Simulation::rebalance_and_rebuild(bool reorder) {
  bool moved = false, keep = false;
  timers_.time("domain", [&] {
    moved = rebalance();
    keep = !moved && !reorder && domain_.keep_halo(p_);
  });
  if (keep) return;
  domain_.drop_ghosts(p_, stepper_.steps_to_move());
  rebuild_neighbourhood(reorder || moved);
}

// Each rank keeps a slice of the gas if it holds all of it (ICs read whole, run.cpp; a restart
// set of another rank count), then the Peano-Hilbert decomposition with particle count as the
// cost moves every gas and collisionless particle (with its step) to its rank.
void Simulation::distribute() {
  if (domain_.num_ranks() == 1) return;
  timers_.time("domain", [&] {
    if (p_.size() == total_particles_) domain_.keep_slice(p_, stepper_.steps_to_move());
    domain_.collectively([&] {
      domain_.decompose(p_, stepper_.steps_to_move(), setup_.box, {}, collisionless_share({}));
    });
  });
}

// A new decomposition of the gas and collisionless particles if their work is out of balance
// (Domain::rebalance); true if it was made. Nothing on one rank.
bool Simulation::rebalance() {
  if (domain_.num_ranks() == 1) return false;
  const std::vector<double> c_work = collisionless_work();
  return domain_.rebalance(p_, stepper_.steps_to_move(), setup_.box, work_per_particle(),
                           collisionless_share(c_work));
}

// The density of `owned`, with the halo widened and the loop redone from the same h if some
// search reached beyond it (never a density from missing neighbours). Returns the reach.
double Simulation::density_within_halo(const std::vector<std::uint32_t>& owned) {
  const std::vector<double> h_before(p_.h.begin(), p_.h.begin() + domain_.owned());
  for (;;) {
    double reach = 0.0;
    domain_.collectively([&] { reach = hydro_->density(p_, tree_, setup_.box, owned); });
    if (domain_.halo_holds(p_, reach)) return reach;
    std::copy(h_before.begin(), h_before.end(), p_.h.begin());
    domain_.drop_ghosts(p_, stepper_.steps_to_move());
    rebuild_neighbourhood(false);
  }
}

// The density of `owned`: on a sub-step (the active particles, right after the ghosts were
// drifted or received) only the fields of `owned` go to the ghosts; otherwise (every particle,
// after kicks or a change of the thermal variable) the ghosts' predicted velocity and thermal
// variable (and from it their weights) are refreshed first and every ghost's fields updated.
// Every rank makes the same choice.
void Simulation::density_phase(const std::vector<std::uint32_t>& owned, bool sub_step) {
  kept_.clear();  // h changes
  timers_.time("density", [&] {
    if (!sub_step) {  // the Cullen & Dehnen indicator reads the neighbours' accelerations too,
                      // y_rate their thermal rates (both new after a force phase of every particle)
      domain_.update_ghosts<double>({&p_.vel_pred[0], &p_.vel_pred[1], &p_.vel_pred[2],
                                     &p_.thermal_pred, &p_.acc[0], &p_.acc[1], &p_.acc[2],
                                     &p_.dthermal_dt});
      hydro_->update_weights(p_, indices_from(domain_.owned(), p_.size()));
    }
    density_within_halo(owned);
    // What the density loop writes (alpha: raised by the Cullen & Dehnen indicator).
    const std::initializer_list<std::vector<double>*> fields{
        &p_.h,       &p_.weight,   &p_.y,           &p_.ytilde, &p_.y_rate, &p_.gradh,
        &p_.density, &p_.num_ngb,  &p_.pressure,    &p_.sound_speed, &p_.div_v, &p_.curl_v,
        &p_.alpha};
    if (!sub_step) {
      domain_.update_ghosts<double>(fields);
      tree_.refresh_h(p_.h);
    } else {  // only the active particles changed, and the ghosts of other ranks' ones
      std::vector<std::uint8_t> flags(domain_.owned(), 0);
      for (const std::uint32_t i : owned) flags[i] = 1;
      domain_.update_ghosts<double>(fields, flags);
      std::vector<std::uint32_t> changed = owned;
      for (std::size_t g = domain_.owned(); g < p_.size(); ++g)
        changed.push_back(static_cast<std::uint32_t>(g));
      tree_.refresh_h(p_.h, changed);
    }
  });
}

// Hydro forces of the gas particles `owned` (with gas), then gravity of those and of the
// collisionless particles `collisionless`, with the mesh's field of every particle at the end of
// a PM step (every particle is active there). The force loop keeps its neighbourhoods for the
// limiter of start_gas_steps when the stepper asks for them (keeps_force_neighbourhoods).
void Simulation::force_phase(const std::vector<std::uint32_t>& owned,
                             const std::vector<std::uint32_t>& collisionless) {
  if (stepper_.keeps_force_neighbourhoods(owned.size(), domain_.owned()))
    kept_.keep_for(owned, p_.size());
  else
    kept_.clear();
  if (has_gas())
    timers_.time("force", [&] {
      domain_.collectively([&] { hydro_->forces(p_, tree_, setup_.box, owned, &kept_); });
    });
  const bool mesh = pm_ && pm_->due(stepper_.now());
  if (gravity_)
    timers_.time("gravity", [&] {
      gravity_->add_accelerations(p_, domain_.owned(), owned, c_, collisionless, mesh);
    });
  if (driving_)
    timers_.time("driving", [&] {
      driving_->advance_to(time_);
      driving_->add_accelerations(p_, owned);
    });
}

template <class Kicks>
void Simulation::kicks(Kicks&& k) {
  const bool exchanges = driving_ || setup_.hydro.eos == EquationOfState::isothermal;
  if (exchanges) kick_work_.before(p_, domain_.owned());
  k();
  if (!exchanges) return;
  const KickEnergy e = kick_work_.after(p_);
  std::array<double, 2> sums{e.driving_work, e.heat_removed};
  domain_.sum_each(sums);
  energy_in_ += sums[0];
  energy_out_ += sums[1];
}

void Simulation::prepare(bool has_smoothing_length, ThermalVariable ic_thermal) {
  if (!has_gas()) {
    distribute();
    force_phase({}, collisionless_all());
    return;
  }
  if (!has_smoothing_length) {
    // On the whole IC, alike on every rank (each has read it), as on one rank.
    timers_.time("tree", [&] { sort_owned_in_tree_order(); });
    p_.h = guess_smoothing_lengths(tree_, p_.pos, setup_.hydro.num_ngb);
  }
  distribute();
  rebuild_neighbourhood(true);
  initialize_alpha(p_, setup_.hydro.viscosity);
  initialize_thermal(ic_thermal);
  p_.vel_pred = p_.vel;
  inject_energy();
  density_phase(owned_all(), false);
  force_phase(owned_all(), collisionless_all());
}

void Simulation::initialize_thermal(ThermalVariable ic_thermal) {
  if (setup_.hydro.eos == EquationOfState::isothermal) {  // A = c_s^2 whatever the ICs hold
    initialize_thermal_state(p_, setup_.hydro, [&] { density_phase(owned_all(), false); }, domain_,
                             domain_.owned());
  } else if (ic_thermal == ThermalVariable::entropy) {  // make_run_setup refused them unless A is evolved
    p_.thermal_pred = evolved_field(setup_.hydro).of(p_);
  } else {
    domain_.collectively([&] { require_positive_internal_energy(p_, domain_.owned()); });
    initialize_thermal_state(p_, setup_.hydro, [&] { density_phase(owned_all(), false); }, domain_,
                             domain_.owned());
  }
}

// InjectionEnergy into the InjectionParticles nearest InjectionCentre (hydro/energy_injection.hpp).
void Simulation::inject_energy() {
  const Injection& inj = setup_.injection;
  if (inj.energy == 0.0) return;
  density_phase(owned_all(), false);  // the fields of the state before the injection
  const InjectionResult r = psph::inject_energy(
      p_, setup_.hydro, setup_.box, inj, [&] { density_phase(owned_all(), false); }, domain_,
      domain_.owned());
  if (domain_.is_root())
    fmt::print("energy injection: {:.9g} into {} particles ({}) around ({:.6g}, {:.6g}, {:.6g}): "
               "entropy scale {:.9g}, relative energy error {:.3e} after {} density updates\n",
               inj.energy, inj.count, choice_name(injection_shape_choices, inj.shape),
               inj.centre[0], inj.centre[1], inj.centre[2], r.lambda, r.relative_error,
               r.density_updates);
}

// Density and forces of the active gas particles, forces of the active collisionless ones. The
// inactive neighbours' kernel sums are their predictions at this time (state_prediction.hpp),
// as in GADGET-2 and SWIFT; docs/architecture.md, "What a step costs".
void Simulation::compute_forces(const std::vector<std::uint32_t>& active,
                                const std::vector<std::uint32_t>& active_c) {
  if (has_gas()) density_phase(active, true);
  force_phase(active, active_c);
}

// New steps (bins and opening kicks) of the gas and collisionless particles active now. Each set
// asks for its own bins; with a global step (IndividualTimesteps 0) every particle takes the
// smallest over both, so the collisionless particles' smallest caps the gas's, and they then take
// the bin the gas took. In TreePM a new PM step opens first where the last one closed, and no bin
// exceeds the PM step's.
void Simulation::start_steps(const std::vector<std::uint32_t>& active,
                             const std::vector<std::uint32_t>& active_c) {
  std::vector<int> bins;
  int pm_bin = Timeline::max_bin;
  timers_.time("timestep", [&] {
    if (pm_ && !pm_->open())
      pm_->start(p_, domain_.owned(), c_, stepper_.timeline(), stepper_.now());
    if (pm_) pm_bin = pm_->bin();
    domain_.collectively([&] {
      bins = c_stepper_.requested_bins(c_, active_c, stepper_.timeline(), stepper_.now());
    });
  });
  for (int& bin : bins) bin = std::min(bin, pm_bin);
  const bool global = !setup_.timestep.individual;
  int smallest = bins.empty() ? pm_bin : *std::min_element(bins.begin(), bins.end());
  if (global) smallest = static_cast<int>(domain_.min(static_cast<double>(smallest)));
  const int gas_bin = start_gas_steps(active, global ? smallest : pm_bin);
  if (global) std::fill(bins.begin(), bins.end(), std::min(gas_bin, smallest));
  timers_.time("timestep", [&] {
    c_stepper_.start_steps(c_, active_c, bins, stepper_.timeline(), stepper_.now());
  });
}

// New steps (bins, limiter, opening kicks) of the gas particles active now, none above max_bin;
// the records of the kicked and woken particles then go to their ghosts. Returns the bin of the
// first active particle (the common one of a global step), max_bin if none.
int Simulation::start_gas_steps(const std::vector<std::uint32_t>& active, int max_bin) {
  if (!has_gas()) return max_bin;
  timers_.time("timestep", [&] {
    kicks([&] {
      domain_.collectively(
          [&] { stepper_.start_steps(p_, tree_, active, ghost_steps(active), max_bin, &kept_); });
    });
  });
  const int bin = active.empty() ? max_bin : stepper_.steps().bin[active.front()];
  if (domain_.num_ranks() == 1) return bin;
  timers_.time("halo", [&] {
    std::vector<std::uint8_t> changed(domain_.owned(), 0);
    for (const std::uint32_t i : active) changed[i] = 1;
    for (const std::uint32_t j : stepper_.woken()) changed[j] = 1;
    domain_.update_changed_ghosts(p_, stepper_.steps_to_move(), changed);
  });
  return bin;
}

// A new output interval: every particle starts a step at its beginning and is synchronised at
// its end, where the density fields are recomputed for the kicked state and a snapshot is written.
void Simulation::begin_segment() {
  stepper_.begin_segment(time_, std::min(next_snapshot_time_, setup_.time_max));
  if (pm_) pm_->begin_segment();
  start_steps(owned_all(), collisionless_all());
}

// One synchronisation point: drift (owned particles and ghosts), rebalance, halo and tree,
// density and forces, closing kicks (at the end of a PM step also the long-range one); at the
// segment end the density fields of the kicked state; the conservation row, the state check and,
// unless the segment ends, the new steps.
void Simulation::step() {
  using clock = std::chrono::steady_clock;
  const auto step_start = clock::now();
  double dt = 0.0;
  timers_.time("drift", [&] {
    domain_.collectively(
        [&] { dt = stepper_.drift_to_next(p_, *hydro_, c_stepper_.next_end()); });
    c_stepper_.drift(c_, dt);
    if (pm_) pm_->drift(p_, dt);
  });
  time_ = stepper_.time();
  if (has_gas())
    rebalance_and_rebuild(refit_tree());
  else if (domain_.num_ranks() > 1)  // a pure N-body run
    timers_.time("domain", [&] { rebalance(); });
  const std::vector<std::uint32_t> active = stepper_.active(domain_.owned());
  const std::vector<std::uint32_t> active_c = c_stepper_.active(stepper_.now());
  const bool pm_end = pm_ && pm_->due(stepper_.now());
  compute_forces(active, active_c);
  timers_.time("kick", [&] {
    kicks([&] { stepper_.finish_steps(p_, *hydro_, active); });
    c_stepper_.finish_steps(c_, active_c, stepper_.timeline());
    if (pm_end) pm_->close(p_, domain_.owned(), c_, stepper_.timeline());
    else if (pm_) pm_->predict(p_, active, stepper_.timeline(), stepper_.now());
  });
  ++step_;
  const long long active_count =
      domain_.sum(static_cast<long long>(active.size() + active_c.size()));
  particle_updates_ += active_count;
  if (stepper_.segment_done() && has_gas()) density_phase(owned_all(), false);
  log_step(dt);
  // NaN/Inf or non-positive h, m, A, u stop the run naming step, particle and field: the active
  // particles, whose non-evolved variable is brought up to date first (snapshots do all).
  update_thermal_bookkeeping(p_, setup_.hydro, active);
  domain_.collectively([&] { check_particle_state(p_, active, step_, time_); });
  if (!stepper_.segment_done()) start_steps(active, active_c);
  print_progress(dt, std::chrono::duration<double>(clock::now() - step_start).count(),
                 active_count);
}

// One collective write of every rank's particles, in ParticleIDs order (io/snapshot_writer.hpp).
void Simulation::write_snapshot() {
  const auto name = fmt::format("{}_{:03d}.hdf5", setup_.snapshot_base, snapshot_number_);
  timers_.time("snapshot", [&] {
    update_thermal_bookkeeping(p_, setup_.hydro);
    SnapshotInfo info;
    info.format = setup_.snapshot_format;
    info.time = time_;
    info.box = setup_.box;
    info.units = setup_.units;
    info.gamma = setup_.hydro.gas().gamma;  // the exponent of P = A rho^gamma (1: isothermal)
    info.formulation = std::string(formulation_name(setup_.hydro));
    info.kernel = std::string(kernel_name(setup_.hydro.kernel));
    info.num_ngb = setup_.hydro.num_ngb;
    info.parameters = setup_.parameters;
    const EvolvedField evolved = evolved_field(setup_.hydro);
    info.evolved = evolved.variable;
    info.kick_exponent = evolved.kick_exponent;
    info.write_acceleration = info.write_thermal_rate = setup_.output_accelerations;
    info.write_potential = gravity_.has_value();
    info.write_long_range = info.write_acceleration && pm_.has_value();
    domain_.collectively([&] {
      psph::write_snapshot(setup_.output_dir / name, p_, domain_.owned(), c_, info,
                           domain_.comm(), setup_.files_per_snapshot);
    });
  });
  if (setup_.power_spectrum_grid > 0)
    timers_.time("spectra", [&] {
      write_snapshot_spectra(setup_.output_dir / name, p_, setup_.box, setup_.hydro.kernel,
                             setup_.power_spectrum_grid, time_, domain_);
    });
  ++snapshot_number_;
  next_snapshot_time_ = next_output_time(setup_, snapshot_number_, time_);
}

void Simulation::log_step(double dt) {
  ConservedTotals local = conserved_totals(p_, setup_.hydro, domain_.owned());
  Vec3Field v = c_stepper_.velocities_at(c_, stepper_.timeline(), stepper_.now());
  if (pm_) pm_->add_to_velocities(v, c_, stepper_.timeline(), stepper_.now());
  add_collisionless_totals(local, c_, v);
  if (gravity_) local.potential = gravity::SelfGravity::potential_energy(p_, domain_.owned(), c_);
  const ConservedTotals totals = summed_over_ranks(local, domain_);
  if (!domain_.is_root()) return;
  if (!log_) log_ = std::make_unique<ConservationLog>(setup_.output_dir / "conservation.txt");
  log_->append(step_, time_, dt, totals, {.in = energy_in_, .out = energy_out_});
}

// The progress line of a step; its wall time is the whole step, the new steps included.
void Simulation::print_progress(double dt, double step_wall, long long active) const {
  if (!domain_.is_root()) return;
  fmt::print("step {:6d}  t {:.6e}  dt {:.3e}  active {}  wall {:.3f} s\n", step_, time_, dt,
             active, step_wall);
  std::fflush(stdout);
}

// Figures of this invocation (a continued run counts from its restart).
void Simulation::print_summary(double wall, long steps, long long updates) const {
  const DomainCounters c = domain_.totals();
  const std::array<double, 8> g = gravity_totals();
  const auto here = static_cast<double>(c_.size());  // collisionless: all ranks', the most
  const std::array<double, 2> held{domain_.sum(here), domain_.max(here)};
  if (!domain_.is_root()) return;
  fmt::print("run summary: steps {}, particle updates {}, wall {:.3f} s, updates per second "
             "{:.4g}\n",
             steps, updates, wall, updates / std::max(wall, 1e-300));
  for (const auto& [name, seconds] : timers_.totals())
    fmt::print("  phase {:<10s} {:10.3f} s\n", name, seconds);
  if (gravity_)
    fmt::print("gravity: particle forces {:.0f}, interactions per force {:.0f}{}\n", g[0],
               g[1] / std::max(g[0], 1.0),
               pm_ ? fmt::format(", mesh evaluations {}", gravity_->mesh_evaluations()) : "");
  if (domain_.num_ranks() > 1) print_domain_summary(c, steps, g, held);
}

// Over all ranks: the gravity walks, their interactions, then per gravity::ImportCounters the
// force computations (of all ranks), the nodes, pruned nodes, particles and bytes imported and
// the seconds the imports took.
std::array<double, 8> Simulation::gravity_totals() const {
  std::array<double, 8> g{};
  if (!gravity_) return g;
  const gravity::ImportCounters& in = gravity_->imports();
  g = {static_cast<double>(gravity_->walks()), static_cast<double>(gravity_->interactions()),
       static_cast<double>(in.force_computations), static_cast<double>(in.nodes),
       static_cast<double>(in.pruned), static_cast<double>(in.particles),
       static_cast<double>(in.bytes), in.seconds};
  domain_.sum_each(g);
  return g;
}

// The Domain's counters (all ranks): per halo build the ghosts, per step the bytes sent; the
// collisionless particles (held: their total and the most on one rank) and their exchanges; with
// self-gravity per force computation what a rank imported of the others' trees (gravity_totals;
// its particles are gravity sources of both kinds, the fraction is of all particles).
void Simulation::print_domain_summary(const DomainCounters& c, long run_steps,
                                      const std::array<double, 8>& g,
                                      const std::array<double, 2>& held) const {
  const auto ranks = static_cast<std::uint64_t>(domain_.num_ranks());
  const double builds = static_cast<double>(c.halo_builds / ranks);
  const double ghosts = builds > 0 ? c.ghosts / builds : 0.0;
  const double steps = static_cast<double>(std::max(run_steps, 1L));
  fmt::print("domain: ranks {}, particles {}, halo builds {} (widened {}, kept {} steps), ghosts "
             "per build {:.0f} (halo fraction {:.4f}), per step: record bytes {:.0f}, field "
             "update bytes {:.0f}, changed-record bytes {:.0f}; exchanges {} moving {} particles "
             "({} bytes)\n",
             ranks, total_particles_, builds, c.halo_widenings / ranks, c.halo_keeps / ranks,
             ghosts, ghosts / static_cast<double>(std::max<std::size_t>(total_particles_, 1)),
             c.halo_bytes / steps, c.ghost_update_bytes / steps, c.changed_record_bytes / steps,
             c.exchanges / ranks, c.exchanged_particles, c.exchange_bytes);
  if (held[0] > 0)
    fmt::print("domain: collisionless particles {:.0f}, per rank mean {:.0f}, largest {:.0f}; "
               "exchanges moving {} of them ({} bytes)\n",
               held[0], held[0] / static_cast<double>(ranks), held[1],
               c.exchanged_collisionless, c.collisionless_exchange_bytes);
  if (!gravity_) return;
  const double per = std::max(g[2], 1.0);  // force computations of all ranks
  const double all = std::max(static_cast<double>(total_particles_) + held[0], 1.0);
  fmt::print("domain: gravity imports per rank and force computation {:.0f}: nodes {:.0f} "
             "(pruned {:.0f}), particles {:.0f} (import fraction {:.4f}), bytes {:.0f}, {:.4f} s\n",
             g[2] / static_cast<double>(ranks), g[3] / per, g[4] / per, g[5] / per,
             g[5] / per / all, g[6] / per, g[7] / per);
}

bool Simulation::finished() const { return stepper_.segment_done() && time_ >= setup_.time_max; }

RunEnd Simulation::run(RestartSchedule& schedule) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const long steps_before = step_;
  const long long updates_before = particle_updates_;
  if (!continued_) {
    write_snapshot();
    log_step(0.0);
  }
  RunEnd end = RunEnd::finished;
  while (!finished()) {
    if (stepper_.segment_done()) begin_segment();
    step();
    if (stepper_.segment_done()) write_snapshot();
    const int signal = at_step_boundary(schedule);
    if (signal != 0 && !finished()) {
      report_stop(signal);
      end = RunEnd::stopped;
      break;
    }
  }
  if (end == RunEnd::finished && last_restart_step_ != step_) write_restart_set();
  const double wall = std::chrono::duration<double>(clock::now() - start).count();
  print_summary(wall, step_ - steps_before, particle_updates_ - updates_before);
  return end;
}

}  // namespace psph
