#pragma once
// One run: the particles, their steps on the integer timeline, the tree, the hydro solver and
// the clock, advanced by a flat pipeline of named, timed phases (drift -> tree -> density ->
// force -> kick -> timestep), with the domain layer sharing explicitly named fields between
// phases. Each output interval is one timeline segment (timestep/timeline.hpp) at whose end every
// particle is synchronised.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "psph/app/conservation_log.hpp"
#include "psph/app/particle_totals.hpp"
#include "psph/app/restart_schedule.hpp"
#include "psph/app/restart_set.hpp"
#include "psph/app/run_setup.hpp"
#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/core/phase_timers.hpp"
#include "psph/domain/domain.hpp"
#include "psph/gravity/self_gravity.hpp"
#include "psph/hydro/hydro_solver.hpp"
#include "psph/timestep/collisionless_stepper.hpp"
#include "psph/timestep/hierarchical_stepper.hpp"
#include "psph/timestep/long_range_stepper.hpp"
#include "psph/tree/kept_neighbourhoods.hpp"
#include "psph/tree/octree.hpp"
#include "psph/turbulence/driving_work.hpp"
#include "psph/turbulence/turbulence_driving.hpp"

namespace psph {

class Simulation {
 public:
  // A run from initial conditions (each rank its slice, or all of them alike; the first
  // decomposition distributes them): prepares the state (h, thermal variable, energy injection,
  // first forces).
  Simulation(const RunSetup& setup, InitialConditions ic, Domain& domain);
  // A run continued from a restart set (restart_hooks.cpp): on the set's rank count each rank's
  // saved particles, ghosts and domain state, so the run continues bit for bit; on another rank
  // count every saved particle, decomposed anew.
  Simulation(const RunSetup& setup, RestartSet set, Domain& domain);
  // Writes snapshot 000 (unless continued), then steps to TimeMax writing snapshots every
  // TimeBetSnapshot and a conservation row after every step. At each step boundary it checks
  // particle count and mass and writes a restart set when the schedule or a stop signal asks;
  // after a stop signal it returns RunEnd::stopped, otherwise it writes a last set at TimeMax.
  RunEnd run(RestartSchedule& schedule);

 private:
  Simulation(const RunSetup& setup, Particles particles, std::size_t total, Collisionless c,
             Domain& domain);
  bool has_gas() const { return total_particles_ > 0; }  // else a pure N-body run
  void prepare(bool has_smoothing_length, ThermalVariable ic_thermal);
  void distribute();
  bool rebalance();
  void initialize_thermal(ThermalVariable ic_thermal);
  void inject_energy();
  void sort_owned_in_tree_order();
  void build_tree();
  void record_tree_build();
  bool refit_tree();  // true (on every rank) when the tree should be rebuilt
  void restore_tree(const Vec3Field& build_pos);
  void rebuild_neighbourhood(bool reorder);
  void rebalance_and_rebuild(bool reorder);
  void density_phase(const std::vector<std::uint32_t>& owned, bool sub_step);
  double density_within_halo(const std::vector<std::uint32_t>& owned);
  void force_phase(const std::vector<std::uint32_t>& owned,
                   const std::vector<std::uint32_t>& collisionless);
  template <class Kicks>
  void kicks(Kicks&& k);  // k(); its driving work, heat removed to energy_in_, _out_ (collective)
  void begin_segment();
  void step();
  void compute_forces(const std::vector<std::uint32_t>& active,
                      const std::vector<std::uint32_t>& active_c);
  void start_steps(const std::vector<std::uint32_t>& active,
                   const std::vector<std::uint32_t>& active_c);
  int start_gas_steps(const std::vector<std::uint32_t>& active, int max_bin);
  std::vector<std::uint32_t> collisionless_all() const;
  void write_snapshot();
  void log_step(double dt);
  void print_progress(double dt, double step_wall, long long active) const;
  bool finished() const;  // at TimeMax, every particle synchronised
  void print_summary(double wall, long steps, long long updates) const;
  std::array<double, 8> gravity_totals() const;
  void print_domain_summary(const DomainCounters& c, long steps,
                            const std::array<double, 8>& gravity,
                            const std::array<double, 2>& collisionless_held) const;
  std::vector<std::uint32_t> owned_all() const;
  ParticleTotals run_totals() const;  // gas of all ranks and collisionless: count and mass
  GhostSteps ghost_steps(const std::vector<std::uint32_t>& active);
  std::vector<double> work_per_particle() const;
  std::vector<double> collisionless_work() const;
  CollisionlessShare collisionless_share(std::span<const double> cost);

  // Restart hooks (restart_hooks.cpp).
  void restore_domain(std::optional<DomainState> saved, const Vec3Field& tree_build);
  int at_step_boundary(RestartSchedule& schedule);  // the stop signal agreed by all ranks, or 0
  void report_stop(int signal) const;
  void write_restart_set();
  RestartHeader restart_header() const;
  RestartRun restart_run() const;
  void continue_log();

  const RunSetup& setup_;
  Domain& domain_;
  Particles p_;  // this rank's particles at [0, domain_.owned()), then the ghosts
  HierarchicalStepper stepper_;
  Collisionless c_;  // this rank's collisionless particles (of its Peano-Hilbert segment)
  CollisionlessStepper c_stepper_;  // their steps, on stepper_'s timeline
  Octree tree_;
  Vec3Field tree_build_pos_;           // positions (owned, ghosts) of the tree's last build
  double tree_spread_at_build_ = 0.0;  // its Octree::leaf_spread() then
  KeptNeighbourhoods kept_;            // the force loop's, for the limiter (force_phase)
  std::unique_ptr<HydroSolver> hydro_;
  PhaseTimers timers_;
  std::unique_ptr<ConservationLog> log_;  // root rank only
  double time_ = 0.0;
  long step_ = 0;
  int snapshot_number_ = 0;
  double next_snapshot_time_ = 0.0;
  long long particle_updates_ = 0;  // over all ranks
  std::size_t total_particles_ = 0;
  ParticleTotals start_totals_;  // count and mass after prepare(), kept across restarts
  bool continued_ = false;       // built from a restart set
  std::optional<TurbulenceDriving> driving_;  // TurbDriveAcceleration > 0
  std::optional<gravity::SelfGravity> gravity_;  // SelfGravity 1
  std::optional<LongRangeStepper> pm_;           // SelfGravity 1 in a periodic box: TreePM's PM step
  DrivingWork kick_work_;
  double energy_in_ = 0.0;       // driving work of the run, all ranks (conservation E_in)
  double energy_out_ = 0.0;      // heat an isothermal gas removed, all ranks (E_out)
  long last_restart_step_ = -1;  // step of the last restart set written or read
};

}  // namespace psph
