#pragma once
// Self-gravity in the step loop: at each force computation a tree over this rank's gas and
// collisionless particles (psph's octree with gravity_leaf_size and the quadrupole moments of
// GravityTree), walked by the active particles only; on several ranks each walk continues into
// what the other ranks sent of their trees for this rank's targets (tree_import.hpp). A gas
// particle's gravitational acceleration is added to the hydro acceleration, a collisionless
// particle's is its whole acceleration; the potential and |a_grav| (the relative criterion's old
// acceleration for the next walk) are kept in Particles and Collisionless. In a periodic box (gas
// only) the walk is TreePM's short-range one and the mesh's long-range field (recomputed at every
// force computation, over the ranks' slabs, tree_pm.hpp) is added.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/gravity/gravity_config.hpp"
#include "psph/ranks/ranks.hpp"
#include "psph/tree/octree.hpp"

namespace psph::gravity {

class PmMesh;
class GravityTree;
struct TreeImport;

// What the walks imported from other ranks, summed over the force computations (this rank's).
struct ImportCounters {
  std::uint64_t force_computations = 0;  // with imports: on several ranks
  std::uint64_t nodes = 0, pruned = 0, particles = 0, bytes = 0;
  double seconds = 0.0;  // wall time of the boxes, the essential parts and the exchange
};

class SelfGravity {
 public:
  // A periodic box needs config.tree_pm (gravity_config_from_params checked it). ranks: those the
  // particles are spread over (the default: one process; then no MPI call is made but the mesh's
  // on MPI_COMM_SELF).
  SelfGravity(const GravityConfig& config, const Box& box, const Ranks& ranks = Ranks());
  ~SelfGravity();

  // Sources: the gas particles [0, owned) of p (behind them: ghosts, not sources) and every one
  // of c (this rank's). For each of `active` (gas): acc += a_grav, for each of `active_c`
  // (collisionless): acc = a_grav; for both potential = phi and grav_acc_old = |a_grav|. A
  // particle with grav_acc_old 0 (no earlier force) is walked with the geometric criterion
  // ErrTolTheta, as GADGET-2's first force. Collective over the ranks.
  void add_accelerations(Particles& p, std::size_t owned, std::span<const std::uint32_t> active,
                         Collisionless& c, std::span<const std::uint32_t> active_c);
  // The potential energy sum m_i phi_i / 2 of the gas [0, owned) and then of c, summed in index
  // order (pairs counted once; exact when every particle's potential is of the current
  // positions: after a force computation of all of them, as at every synchronisation point).
  static double potential_energy(const Particles& p, std::size_t owned, const Collisionless& c);
  // Node and particle interactions of this rank's walks so far, and the number of walks
  // (particle forces).
  std::uint64_t interactions() const { return interactions_; }
  std::uint64_t walks() const { return walks_; }
  const ImportCounters& imports() const { return imports_; }

 private:
  TreeImport import_for(const GravityTree& tree, std::span<const double> old_acc,
                        std::span<const std::uint32_t> rows);
  double mass_of_all_ranks(const GravityTree& tree) const;

  GravityConfig config_;
  Box box_;
  Ranks ranks_;
  Octree tree_{gravity_leaf_size};
  std::unique_ptr<PmMesh> mesh_;  // periodic boxes: TreePM's mesh, over the ranks' slabs
  std::uint64_t interactions_ = 0, walks_ = 0;
  ImportCounters imports_;
};

}  // namespace psph::gravity
