#pragma once
// The domain layer: what the physics code knows of the ranks (docs/architecture.md,
// "Parallelism"); its collectives go through the ranks layer (ranks/ranks.hpp).
// Each rank owns the particles of one contiguous segment of the Peano-Hilbert key order, chosen
// for equal cost (decompose): the gas at indices [0, owned()) of its arrays and the collisionless
// particles (GADGET types 1-5, a structure of their own) whose keys lie in the same segment, the
// cut made on the cost of both together. Behind the gas, at [owned(), owned() + ghosts()), it
// holds ghost copies of the other ranks' gas particles that can interact with its own
// (build_halo; the collisionless particles have no ghosts: they only need gravity, whose tree
// import is not a halo). Physics loops run over owned indices only; the tree covers owned and
// ghosts. Between phases update_ghosts() refreshes named fields of the ghosts. As a Reductions it
// gives physics code global sums and extrema without a communicator.
#include <mpi.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/core/reductions.hpp"
#include "psph/domain/domain_state.hpp"
#include "psph/domain/exchange.hpp"
#include "psph/domain/halo.hpp"
#include "psph/ranks/ranks.hpp"
#include "psph/timestep/particle_steps.hpp"

namespace psph {

struct DomainOptions {
  double imbalance_limit = 1.1;  // DomainImbalanceLimit: rebalance when max / mean cost exceeds it
  double halo_margin = 1.1;      // DomainHaloMargin: ghosts out to margin * max(h_j, hmax_r)
  double halo_skin = 0.1;        // DomainHaloSkin: plus 2 skin, skin = this times the largest h
  int samples_per_rank = 0;      // key samples per rank for the first splitters; 0: 32
};

// The collisionless particles a decomposition moves with the gas: their structure, their steps
// (indexed alike) and the cost of each (empty: none). particles null: a gas-only decomposition.
struct CollisionlessShare {
  Collisionless* particles = nullptr;
  ParticleSteps* steps = nullptr;
  std::span<const double> cost;
};

// Communication per run, summed over ranks by totals().
struct DomainCounters {
  std::uint64_t exchanges = 0, exchanged_particles = 0, exchange_bytes = 0;
  std::uint64_t exchanged_collisionless = 0, collisionless_exchange_bytes = 0;
  std::uint64_t halo_builds = 0, halo_widenings = 0, ghosts = 0, halo_records = 0;
  std::uint64_t halo_bytes = 0, ghost_update_bytes = 0, changed_record_bytes = 0;
  std::uint64_t halo_keeps = 0;  // steps that kept the halo (drifted ghosts) instead of a build
};

class Domain : public Reductions {
 public:
  explicit Domain(MPI_Comm comm, DomainOptions options = {});

  int rank() const { return rank_; }
  int num_ranks() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  // For collective I/O only (IC reader, snapshot writer, spectra); physics code never needs it.
  MPI_Comm comm() const { return ranks_.comm(); }
  const Ranks& ranks() const { return ranks_; }

  // --- decomposition ---
  // Moves every particle (with its step state) to the rank whose Peano-Hilbert segment holds it,
  // the segments of equal total cost (cost[i] of gas particle i; empty: 1 each): the gas and,
  // with c, the collisionless particles, on one key grid (over the bounding box of both) and one
  // set of splitters chosen on the cost of both (c.cost[k] of collisionless particle k; empty: 1
  // each). Checks count and mass of each exchange (exchange.hpp). Drops the ghosts first. Does
  // nothing on one rank. Collective.
  void decompose(Particles& p, ParticleSteps& steps, const Box& box, std::span<const double> cost,
                 const CollisionlessShare& c = {});
  // max / mean over ranks of the summed cost of the owned gas particles and the collisionless
  // ones. Collective.
  double imbalance(std::span<const double> cost, std::span<const double> c_cost = {}) const;
  // decompose() if imbalance(cost, c.cost) > DomainImbalanceLimit; true if it did. Collective.
  bool rebalance(Particles& p, ParticleSteps& steps, const Box& box, std::span<const double> cost,
                 const CollisionlessShare& c = {});
  // Keeps the slice [r N / R, (r + 1) N / R) of a particle set (and its steps) that every rank
  // holds alike.
  void keep_slice(Particles& p, ParticleSteps& steps) const;
  void keep_slice(Collisionless& c, ParticleSteps& steps) const;

  // --- halo ---
  // Appends the ghosts to this rank's particles p (which must hold none). On one rank: none.
  void build_halo(Particles& p, ParticleSteps& steps, const Box& box);
  // After a drift of owned particles and ghosts: true on every rank if the halo built last
  // still holds every interaction (no particle moved more than the skin since). Collective.
  bool keep_halo(const Particles& p);
  // The whole records of the owned particles with changed[i] (kicked, woken) to their ghosts.
  void update_changed_ghosts(Particles& p, ParticleSteps& steps,
                             const std::vector<std::uint8_t>& changed);
  void drop_ghosts(Particles& p, ParticleSteps& steps) const {
    if (ghosts() > 0) halo_.drop(p, steps);
  }
  // This rank's particle count at the last build_halo() or decompose().
  std::size_t owned() const { return owned_; }
  std::size_t ghosts() const { return size_ == 1 ? 0 : halo_.ghosts(); }
  template <class T>
  void update_ghosts(std::initializer_list<std::vector<T>*> fields) {
    const std::uint64_t before = halo_.volume().update_bytes;
    halo_.update(ranks_, fields);
    counters_.ghost_update_bytes += halo_.volume().update_bytes - before;
  }
  // The same for the owned particles i with flags[i] only.
  template <class T>
  void update_ghosts(std::initializer_list<std::vector<T>*> fields,
                     const std::vector<std::uint8_t>& flags) {
    const std::uint64_t before = halo_.volume().update_bytes;
    halo_.update_flagged(ranks_, fields, flags);
    counters_.ghost_update_bytes += halo_.volume().update_bytes - before;
  }
  // After a density loop whose neighbour searches reached at most search_radius from this rank's
  // particles: true on every rank if the halo still holds every neighbour (search_radius within
  // the coverage, and no owned h grown beyond margin times its value at the build). Otherwise the
  // margin is widened for the next build_halo() and false is returned. Collective.
  bool halo_holds(const Particles& p, double search_radius);

  // --- restart sets ---
  // This rank's bookkeeping (owned count, halo margin, halo build); reading it changes nothing.
  DomainState state() const;
  // Continues from state() saved on a domain of as many ranks, the particles (owned, then
  // ghosts) restored as they were then. Throws std::invalid_argument if the state does not fit
  // this rank count or these particles (the restart reader checks a file before).
  void restore(DomainState state, const Particles& p, const Box& box);

  // --- reductions (Reductions) ---
  double sum(double value) const override;
  long long sum(long long value) const override;
  void sum_each(std::span<double> values) const override;
  double min(double value) const override;
  double max(double value) const override;
  std::vector<std::byte> all_gather(std::span<const std::byte> mine) const override;

  // Runs phase() on every rank. If it throws on any rank, every rank throws the same exception
  // type (InputError, RunError, std::bad_alloc, else std::runtime_error) with the message of
  // the lowest failing rank, so all ranks stop together and the message is printed once (by the
  // root).
  void collectively(const std::function<void()>& phase) const;

  // Counters summed over ranks (collective).
  DomainCounters totals() const;
  // Test hook: inject a fault into every following exchange.
  void set_exchange_fault(std::optional<ExchangeFault> fault) { fault_ = fault; }

 private:
  Ranks ranks_;
  int rank_ = 0;
  int size_ = 1;
  DomainOptions options_;
  double margin_;
  std::size_t owned_ = 0;
  Halo halo_;
  DomainCounters counters_;
  std::optional<ExchangeFault> fault_;
};

}  // namespace psph
