#pragma once
// Shared set-up of the timestep tests: a cold periodic lattice with a hot spot, evolved by the
// HierarchicalStepper with the density and force loops run on the active particles only (the
// app's pipeline without MPI, snapshots and logs).
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "psph/hydro/conserved_totals.hpp"
#include "psph/hydro/energy_injection.hpp"
#include "psph/timestep/hierarchical_stepper.hpp"
#include "test_hydro_fixtures.hpp"

namespace psph::test {

// n^3 particles in the periodic unit box (lattice jittered by 0.05 spacings), total mass 1, at
// rest with u = 1 (A = (gamma - 1) u at the mean density 1), then `energy` (if > 0) injected
// (top hat) into the `hot` particles nearest the centre.
class BlastRun {
 public:
  BlastRun(const HydroConfig& cfg, const TimestepConfig& steps, int n, std::size_t hot,
           double energy)
      : cfg_(cfg), solver_(make_hydro_solver(cfg)) {
    std::mt19937_64 rng(2012);
    p_ = stretched_lattice(n, 0.0, 0.05, rng);
    for (std::size_t i = 0; i < p_.size(); ++i) {
      p_.mass[i] = 1.0 / static_cast<double>(p_.size());
      p_.internal_energy[i] = 1.0;
      p_.entropy[i] = cfg.gamma - 1.0;
    }
    guess_h(p_, 1.0, cfg.num_ngb);
    start_state(p_, cfg);
    all_ = all_indices(p_);
    evaluate_density(all_);
    if (energy > 0.0) {
      const Injection inj{.centre = {0.5, 0.5, 0.5}, .count = hot, .energy = energy};
      injection_ = inject_energy(p_, cfg, box_, inj, [&] { evaluate_density(all_); });
    }
    evaluate(all_);
    stepper_ = std::make_unique<HierarchicalStepper>(steps, cfg, box_, p_.size());
  }

  // Density (with tree) and forces of `active`.
  void evaluate(const std::vector<std::uint32_t>& active) {
    evaluate_density(active);
    solver_->forces(p_, tree_, box_, active);
  }
  // As the app: density and forces of the active particles.
  void evaluate_step(const std::vector<std::uint32_t>& active) {
    tree_.build(p_.pos, p_.h, p_.mass, box_);
    solver_->density(p_, tree_, box_, active);
    tree_.refresh_h(p_.h);
    solver_->forces(p_, tree_, box_, active);
  }
  void evaluate_density(const std::vector<std::uint32_t>& active) {
    tree_.build(p_.pos, p_.h, p_.mass, box_);
    solver_->density(p_, tree_, box_, active);
    tree_.refresh_h(p_.h);
  }

  // One synchronisation point of the stepper: drift, forces of the active set, closing kicks;
  // new steps unless the segment is done. Returns the active set.
  std::vector<std::uint32_t> step() {
    stepper_->drift_to_next(p_, *solver_);
    const std::vector<std::uint32_t> active = stepper_->active();
    evaluate_step(active);
    stepper_->finish_steps(p_, *solver_, active);
    if (!stepper_->segment_done()) stepper_->start_steps(p_, tree_, active);
    return active;
  }
  void begin_segment(double t0, double t1) {
    stepper_->begin_segment(t0, t1);
    stepper_->start_steps(p_, tree_, all_);
  }
  // Runs a whole segment; returns the number of particle updates.
  long long run_segment(double t0, double t1) {
    begin_segment(t0, t1);
    long long updates = 0;
    while (!stepper_->segment_done()) updates += static_cast<long long>(step().size());
    return updates;
  }
  // Totals of the synchronised state (density recomputed for the kicked thermal variable).
  ConservedTotals synchronised_totals() {
    evaluate_density(all_);
    return conserved_totals(p_, cfg_);
  }

  Particles& particles() { return p_; }
  HierarchicalStepper& stepper() { return *stepper_; }
  HydroSolver& solver() { return *solver_; }
  const HydroConfig& config() const { return cfg_; }
  const Octree& tree() const { return tree_; }
  const InjectionResult& injection() const { return injection_; }
  const std::vector<std::uint32_t>& all() const { return all_; }

 private:
  HydroConfig cfg_;
  Box box_{{1.0, 1.0, 1.0}, true};
  Particles p_;
  Octree tree_;
  std::unique_ptr<HydroSolver> solver_;
  std::unique_ptr<HierarchicalStepper> stepper_;
  InjectionResult injection_;
  std::vector<std::uint32_t> all_;
};

inline TimestepConfig blast_steps(bool individual, bool limiter, double max_dt) {
  TimestepConfig c;
  c.individual = individual;
  c.limiter = limiter;
  c.max_dt = max_dt;
  return c;
}

// |sum m v| / sum m |v|: zero for exact momentum conservation from rest.
inline double momentum_error(const ConservedTotals& t, const Particles& p) {
  double scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    scale += p.mass[i] * std::hypot(p.vel[0][i], p.vel[1][i], p.vel[2][i]);
  return std::hypot(t.momentum[0], t.momentum[1], t.momentum[2]) / scale;
}

}  // namespace psph::test
