#include "psph/gravity/tree_pm.hpp"

namespace psph::gravity {

GravityResult tree_pm_gravity(PmMesh& mesh, const GravityTree& tree,
                              const GravityOptions& options, double side,
                              const ForceSplit& split, const Vec3Field& pos,
                              std::span<const double> mass,
                              std::span<const double> old_acc_magnitude,
                              std::span<const std::uint32_t> targets,
                              const RemoteSources& remote) {
  GravityResult out =
      short_range_gravity(tree, options, side, split, old_acc_magnitude, targets, remote);
  const GravityResult long_range = mesh.field(pos, mass, options.g);
  for (std::size_t t = 0; t < targets.size(); ++t) {
    for (int a = 0; a < 3; ++a) out.acc[a][t] += long_range.acc[a][targets[t]];
    out.potential[t] += long_range.potential[targets[t]];
  }
  return out;
}

}  // namespace psph::gravity
