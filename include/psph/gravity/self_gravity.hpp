#pragma once
// Self-gravity in the step loop: at each force computation a tree over this rank's gas and
// collisionless particles (psph's octree with gravity_leaf_size and the quadrupole moments of
// GravityTree), walked by the active particles only; on several ranks each walk continues into
// what the other ranks sent of their trees for this rank's targets (tree_import.hpp). A gas
// particle's gravitational acceleration is added to the hydro acceleration, a collisionless
// particle's is its whole acceleration; the potential and |a_grav| (the relative criterion's old
// acceleration for the next walk) are kept in Particles and Collisionless. In a periodic box the
// walk is TreePM's short-range one; the mesh's long-range field (over the ranks' slabs,
// pm_mesh.hpp) is computed only on the PM steps (timestep/long_range_stepper.hpp), for every
// particle, and kept apart in acc_pm and potential_pm.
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
struct GravitySources;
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
  // (collisionless): acc = a_grav, a_grav the tree's field (TreePM: its short-range part); for
  // both potential = phi + potential_pm and grav_acc_old = |a_grav + acc_pm| (the whole field). A
  // particle with grav_acc_old 0 (no earlier force) is walked with the geometric criterion
  // ErrTolTheta, as GADGET-2's first force. With mesh (periodic boxes, on a PM step) the mesh's
  // field of every particle is first stored in acc_pm and potential_pm. Collective over the ranks.
  void add_accelerations(Particles& p, std::size_t owned, std::span<const std::uint32_t> active,
                         Collisionless& c, std::span<const std::uint32_t> active_c,
                         bool mesh = true);
  // The potential energy sum m_i phi_i / 2 of the gas [0, owned) and then of c, summed in index
  // order (pairs counted once; exact when every particle's potential is of the current
  // positions: after a force computation of all of them, as at every synchronisation point).
  static double potential_energy(const Particles& p, std::size_t owned, const Collisionless& c);
  // Node and particle interactions of this rank's walks so far, and the number of walks
  // (particle forces).
  std::uint64_t interactions() const { return interactions_; }
  std::uint64_t walks() const { return walks_; }
  std::uint64_t mesh_evaluations() const { return mesh_evaluations_; }
  const ImportCounters& imports() const { return imports_; }

 private:
  TreeImport import_for(const GravityTree& tree, std::span<const double> old_acc,
                        std::span<const std::uint32_t> rows);
  double mass_of_all_ranks(const GravityTree& tree) const;
  void store_long_range(const GravitySources& s, Particles& p, Collisionless& c);

  GravityConfig config_;
  Box box_;
  Ranks ranks_;
  Octree tree_{gravity_leaf_size};
  std::unique_ptr<PmMesh> mesh_;  // periodic boxes: TreePM's mesh, over the ranks' slabs
  std::uint64_t interactions_ = 0, walks_ = 0, mesh_evaluations_ = 0;
  ImportCounters imports_;
};

}  // namespace psph::gravity
