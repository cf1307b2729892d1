// The density set of a sub-step (HierarchicalStepper::density_set): the active particles and
// every particle within max(h_i, h_j) of one, equal to the brute-force set of all pairs whether
// the walks start from the active particles (few active) or from the inactive ones (most active).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "psph/timestep/hierarchical_stepper.hpp"
#include "psph/tree/octree.hpp"
#include "test_timestep_fixtures.hpp"

namespace psph::test {
namespace {

// All owned j with |x_i - x_j| < max(h_i, h_j) (minimum image) for some active i.
std::vector<std::uint32_t> brute_force_set(const Particles& p, const Box& box,
                                           const std::vector<std::uint32_t>& active) {
  std::vector<std::uint32_t> set;
  for (std::uint32_t j = 0; j < p.size(); ++j) {
    const bool near = std::any_of(active.begin(), active.end(), [&](std::uint32_t i) {
      double r2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double d = box.wrap(p.pos[a][i] - p.pos[a][j], a);
        r2 += d * d;
      }
      const double h = std::max(p.h[i], p.h[j]);
      return r2 < h * h;
    });
    if (near) set.push_back(j);
  }
  return set;
}

// 16^3 jittered lattice particles in the periodic unit box with h from 0.03 to 0.12 (a factor 4,
// so that many pairs are neighbours only through the larger h). The active particles are a slab
// x < X with X from 0.05 to 0.7: the walks start from the active particles below X = 0.5 and from
// the inactive ones above, and a band of inactive particles beyond 0.12 of the slab stays out.
TEST(DensitySet, IsEveryParticleWithinTheLargerSupportOfAnActiveOne) {
  std::mt19937_64 rng(7);
  Particles p = stretched_lattice(16, 0.0, 0.3, rng);
  std::uniform_real_distribution<double> h_dist(0.03, 0.12);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.mass[i] = 1.0 / static_cast<double>(p.size());
    p.h[i] = h_dist(rng);
  }
  const Box box{{1.0, 1.0, 1.0}, true};
  Octree tree;
  tree.build(p.pos, p.h, p.mass, box);
  const HydroConfig cfg =
      config_for({SphFormulation::density_entropy, SmoothingLengthWeight::number, ""});
  const HierarchicalStepper stepper(blast_steps(true, true, 1.0), cfg, box, p.size());
  for (const double slab : {0.05, 0.3, 0.6, 0.7}) {
    std::vector<std::uint32_t> active;
    for (std::uint32_t i = 0; i < p.size(); ++i)
      if (p.pos[0][i] < slab) active.push_back(i);
    const std::vector<std::uint32_t> set = stepper.density_set(p, tree, active);
    EXPECT_EQ(set, brute_force_set(p, box, active)) << "slab x < " << slab;
    EXPECT_LT(set.size(), p.size()) << "slab x < " << slab << ": no particle left out";
  }
}

}  // namespace
}  // namespace psph::test
