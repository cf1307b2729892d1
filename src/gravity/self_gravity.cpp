#include "psph/gravity/self_gravity.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <optional>

#include "psph/gravity/gravity_sources.hpp"
#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/pm_mesh.hpp"
#include "psph/gravity/short_range_gravity.hpp"
#include "psph/gravity/target_boxes.hpp"
#include "psph/gravity/tree_import.hpp"
#include "psph/gravity/tree_pm.hpp"  // pm_settings

namespace psph::gravity {

SelfGravity::SelfGravity(const GravityConfig& config, const Box& box, const Ranks& ranks)
    : config_(config), box_(box), ranks_(ranks) {
  if (box.periodic)
    mesh_ = std::make_unique<PmMesh>(pm_settings(config.tree_pm, box.size[0]),
                                     ranks.communicator());
}

SelfGravity::~SelfGravity() = default;

void SelfGravity::add_accelerations(Particles& p, std::size_t owned,
                                    std::span<const std::uint32_t> active, Collisionless& c,
                                    std::span<const std::uint32_t> active_c, bool mesh) {
  const GravitySources s = gravity_sources(p, owned, c, config_.softening);
  if (mesh && mesh_) store_long_range(s, p, c);
  tree_.build(s.pos, s.support, s.mass, box_);
  const GravityTree tree(tree_, s.pos, s.mass, s.support);
  const std::vector<std::uint32_t> rows = s.rows_of(active, active_c);
  const double side = box_.size[0];
  std::optional<TreeImport> in;
  if (ranks_.size() > 1) in.emplace(import_for(tree, s.old_acc, rows));
  const RemoteSources remote = in ? RemoteSources{&in->tree, mass_of_all_ranks(tree)}
                                  : RemoteSources{};
  const GravityResult r =
      mesh_ ? short_range_gravity(tree, config_.options, side, force_split(config_.tree_pm, side),
                                  s.old_acc, rows, remote)
            : tree_gravity(tree, config_.options, s.old_acc, rows, remote);
  // The whole field: the walk's and the mesh's (zero in an open box, where the particles hold
  // no acc_pm, potential_pm), as tree_pm_gravity sums them.
  const bool pm = mesh_ != nullptr;
  const auto record = [&r, pm](auto& q, std::uint32_t i, std::size_t k) {
    const auto mesh = [pm, i](const std::vector<double>& field) { return pm ? field[i] : 0.0; };
    q.potential[i] = r.potential[k] + mesh(q.potential_pm);
    q.grav_acc_old[i] = std::hypot(r.acc[0][k] + mesh(q.acc_pm[0]),
                                   r.acc[1][k] + mesh(q.acc_pm[1]),
                                   r.acc[2][k] + mesh(q.acc_pm[2]));
  };
  for (std::size_t k = 0; k < active.size(); ++k) {  // the gas: added to the hydro acceleration
    for (int a = 0; a < 3; ++a) p.acc[a][active[k]] += r.acc[a][k];
    record(p, active[k], k);
  }
  for (std::size_t k = active.size(); k < rows.size(); ++k) {  // collisionless: gravity alone
    const std::uint32_t i = active_c[k - active.size()];
    for (int a = 0; a < 3; ++a) c.acc[a][i] = r.acc[a][k];
    record(c, i, k);
  }
  interactions_ += r.node_interactions + r.particle_interactions;
  walks_ += rows.size();
}

// The mesh's field of every source (collective): the gas's rows, then the collisionless ones.
void SelfGravity::store_long_range(const GravitySources& s, Particles& p, Collisionless& c) {
  const GravityResult r = mesh_->field(s.pos, s.mass, config_.options.g);
  for (std::size_t i = 0; i < s.num_gas; ++i) {
    for (int a = 0; a < 3; ++a) p.acc_pm[a][i] = r.acc[a][i];
    p.potential_pm[i] = r.potential[i];
  }
  for (std::size_t k = 0; k < c.size(); ++k) {
    for (int a = 0; a < 3; ++a) c.acc_pm[a][k] = r.acc[a][s.num_gas + k];
    c.potential_pm[k] = r.potential[s.num_gas + k];
  }
  ++mesh_evaluations_;
}

// What the other ranks' trees give the targets `rows` of this rank's tree (collective), counted.
TreeImport SelfGravity::import_for(const GravityTree& tree, std::span<const double> old_acc,
                                   std::span<const std::uint32_t> rows) {
  const auto start = std::chrono::steady_clock::now();
  const double side = box_.size[0];
  const WalkGeometry geometry =
      mesh_ ? WalkGeometry{true, side, force_split(config_.tree_pm, side).cutoff} : WalkGeometry{};
  TreeImport in = import_tree(ranks_, tree, target_boxes(tree, config_.options, old_acc, rows),
                              config_.options, geometry);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  imports_ = {imports_.force_computations + 1, imports_.nodes + in.nodes,
              imports_.pruned + in.pruned,     imports_.particles + in.particles,
              imports_.bytes + in.bytes,       imports_.seconds + took.count()};
  return in;
}

// The mass of every rank's tree (collective; ordered, so alike on every rank).
double SelfGravity::mass_of_all_ranks(const GravityTree& tree) const {
  std::array<double, 1> mass{tree.nodes().empty() ? 0.0 : tree.nodes()[0].mass};
  ranks_.ordered_sum_each(mass);
  return mass[0];
}

double SelfGravity::potential_energy(const Particles& p, std::size_t owned,
                                     const Collisionless& c) {
  double sum = 0.0;
  for (std::size_t i = 0; i < owned; ++i) sum += p.mass[i] * p.potential[i];
  for (std::size_t i = 0; i < c.size(); ++i) sum += c.mass[i] * c.potential[i];
  return 0.5 * sum;
}

}  // namespace psph::gravity
