#include "psph/timestep/hierarchical_stepper.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/hydro/parallel_threshold.hpp"
#include "psph/timestep/kick_drift.hpp"
#include "psph/timestep/step_kicks.hpp"
#include "psph/timestep/timestep_criteria.hpp"

namespace psph {

HierarchicalStepper::HierarchicalStepper(const TimestepConfig& steps, const HydroConfig& hydro,
                                         const Box& box, std::size_t n,
                                         const Reductions& reductions)
    : cfg_(steps), viscosity_(hydro.viscosity), evolved_(evolved_field(hydro)),
      box_(box), reductions_(&reductions) {
  steps_.resize(n);
}

void HierarchicalStepper::begin_segment(double t0, double t1) {
  timeline_ = Timeline(t0, t1);
  now_ = 0;
}

void HierarchicalStepper::restore(const Timeline& timeline, Tick now, ParticleSteps steps) {
  timeline_ = timeline;
  now_ = now;
  steps_ = std::move(steps);
}

// The bin each active particle asks for: its timestep rounded down to a bin, no larger than the
// bins synchronised now and max_bin; with a global step, the smallest of them for all. A step
// that cannot be taken sets `error` (thrown by the caller once every rank knows whether some
// rank failed).
std::vector<int> HierarchicalStepper::requested_bins(const Particles& p,
                                                     std::span<const std::uint32_t> active,
                                                     int max_bin, std::string& error) const {
  std::vector<int> bins(active.size(), Timeline::max_bin);
  for (std::size_t k = 0; k < active.size() && error.empty(); ++k) {
    const std::uint32_t i = active[k];
    try {
      const double dt = particle_timestep(p, i, cfg_);
      const auto who = [&] {
        return fmt::format("particle ID {} at ({:.9g}, {:.9g}, {:.9g})", p.id[i], p.pos[0][i],
                           p.pos[1][i], p.pos[2][i]);
      };
      bins[k] = std::min(timeline_.requested_bin(dt, now_, who), max_bin);
    } catch (const RunError& e) {
      error = e.what();
    }
  }
  if (!cfg_.individual) {
    // The smallest bin over all ranks (a rank without active particles contributes max_bin).
    int smallest = bins.empty() ? max_bin : *std::min_element(bins.begin(), bins.end());
    smallest = static_cast<int>(reductions_->min(static_cast<double>(smallest)));
    std::fill(bins.begin(), bins.end(), smallest);
  }
  return bins;
}

// The own steps the limiter compares: the active particles' new ones, set here and sent to their
// ghosts, and the others' from the start of their steps. Only the active particles are evaluated.
OwnSteps HierarchicalStepper::own_steps(Particles& p, std::span<const std::uint32_t> active,
                                        const GhostSteps& ghosts) const {
  const auto n = static_cast<std::int64_t>(active.size());
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k) p.own_dt[active[k]] = unchecked_timestep(p, active[k], cfg_);
  ghosts.share_values(p.own_dt);
  return {p.own_dt, timeline_};
}

void HierarchicalStepper::start_steps(Particles& p, const Octree& tree,
                                      std::span<const std::uint32_t> active, GhostSteps ghosts,
                                      int max_bin, const KeptNeighbourhoods* kept) {
  std::string error;
  std::vector<int> bins = requested_bins(p, active, max_bin, error);
  // Every rank stops here if one failed; only the failing ranks throw (Domain::collectively
  // then reports the lowest one's message on all).
  if (reductions_->max(error.empty() ? 0.0 : 1.0) > 0.0) {
    if (!error.empty()) throw RunError(error);
    return;
  }
  std::vector<WakeUp> wake_ups;
  ghosts.active = active_ghosts(ghosts.owned_of(p.size()));
  if (cfg_.individual && cfg_.limiter)
    wake_ups = limiter_.apply(tree, p, steps_, active, now_, cfg_.limiter_bins, bins,
                              own_steps(p, active, ghosts), ghosts, kept);
  for (std::size_t k = 0; k < active.size(); ++k) {
    const std::uint32_t i = active[k];
    steps_.bin[i] = bins[k];
    steps_.begin[i] = now_;
    steps_.end[i] = now_ + Timeline::step(bins[k]);
  }
  half_kicks(p, active, half_steps(steps_, timeline_, active), evolved_, viscosity_);
  apply_wake_ups(p, steps_, timeline_, now_, wake_ups, box_, evolved_);
  woken_.clear();
  for (const WakeUp& w : wake_ups) woken_.push_back(w.particle);
}

double HierarchicalStepper::drift_to_next(Particles& p, HydroSolver& hydro, Tick other_end) {
  // Ticks below 2^53 are exact as doubles.
  const Tick mine = std::min(steps_.next_end(), other_end);
  const Tick next = static_cast<Tick>(reductions_->min(static_cast<double>(mine)));
  const double dt = timeline_.duration(now_, next);
  drift(p, dt, box_);
  if (const std::size_t bad = hydro.predict(p, dt); bad < p.size())
    throw predicted_thermal_error(p, static_cast<std::uint32_t>(bad), evolved_, dt);
  now_ = next;
  return dt;
}

std::vector<std::uint32_t> HierarchicalStepper::active(std::size_t owned) const {
  std::vector<std::uint32_t> list = steps_.active_at(now_);
  const auto end = std::min(owned, steps_.size());
  list.erase(std::lower_bound(list.begin(), list.end(), end), list.end());
  return list;
}

std::vector<std::uint32_t> HierarchicalStepper::active_ghosts(std::size_t owned) const {
  std::vector<std::uint32_t> list;
  for (std::size_t g = owned; g < steps_.size(); ++g)
    if (now_ == 0 || steps_.end[g] == now_) list.push_back(static_cast<std::uint32_t>(g));
  return list;
}

void HierarchicalStepper::finish_steps(Particles& p, HydroSolver& hydro,
                                       std::span<const std::uint32_t> active) {
  half_kicks(p, active, half_steps(steps_, timeline_, active), evolved_, viscosity_);
  synchronize_predicted(p, active, evolved_);
  hydro.express_kicked(p, active);
}

}  // namespace psph
