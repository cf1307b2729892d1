// Octree neighbour search: every query is checked against a brute-force loop over all particles,
// and the node data (ranges, bounding boxes, h_max, moments) against direct sums.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/tree/leaf_groups.hpp"
#include "psph/tree/morton_key.hpp"
#include "psph/tree/neighbour_block.hpp"
#include "psph/tree/octree.hpp"
#include "psph/tree/smoothing_length_guess.hpp"

namespace psph {
namespace {

// The tree and the brute-force reference evaluate the same expressions on the same numbers, so
// dx and r2 agree bitwise; 1e-14 (about 20 ulp of the largest coordinate, |x| < 5) only allows
// for a compiler contracting the two differently into fused multiply-adds.
constexpr double kRoundoff = 1e-14;

struct ParticleSet {
  Vec3Field pos;
  std::vector<double> h, mass;
  Box box;
  std::size_t size() const { return h.size(); }
  std::array<double, 3> x(std::size_t i) const { return {pos[0][i], pos[1][i], pos[2][i]}; }
};

struct Neighbour {
  std::uint32_t j;
  double dx, dy, dz, r2;
};

enum class Distribution { uniform, clustered, near_boundary };

struct Case {
  Distribution distribution;
  bool periodic;
  std::uint32_t leaf_size;  // small leaves give deep trees; the default gives the tuned shape
};

// Sides 1 x 0.5 x 2 (volume 1). Open-box sets are shifted away from the origin.
constexpr std::array<double, 3> kSide{1.0, 0.5, 2.0};
constexpr std::array<double, 3> kOpenOrigin{-3.0, 2.0, 0.25};
constexpr std::size_t kNumParticles = 3000;
// h in [h0, 2 h0): with n = 3000 per unit volume about 40 neighbours, and 2 h0 < L_y / 2.
constexpr double kH0 = 0.098;

void add_particle(ParticleSet& s, const std::array<double, 3>& x, double h, double m) {
  for (int a = 0; a < 3; ++a) s.pos[a].push_back(s.box.into_box(x[a], a));
  s.h.push_back(h);
  s.mass.push_back(m);
}

// Uniform in the box; near_boundary puts each coordinate within 2 h0 of a face with probability
// 1/2, so 1/8 of the particles sit near corners and 3/8 near edges.
void add_spread(ParticleSet& s, std::size_t n, bool near_faces, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<double, 3> x{};
    for (int a = 0; a < 3; ++a) {
      const bool near = near_faces && u(rng) < 0.5;
      const double t = near ? 2.0 * kH0 * u(rng) : kSide[a] * u(rng);
      x[a] = (near && u(rng) < 0.5 ? kSide[a] - t : t);
    }
    add_particle(s, x, kH0 * (1.0 + u(rng)), 0.5 + u(rng));
  }
}

// A ball of n particles whose density is 1000 times that of n_background particles spread over
// the unit volume; its centre is 0.03 L from the lower faces, so in periodic boxes it wraps.
void add_clump(ParticleSet& s, std::size_t n, std::size_t n_background, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double radius = std::cbrt(3.0 * n / (4.0 * std::numbers::pi * 1000.0 * n_background));
  // Mean spacing is 1000^(1/3) = 10 times smaller, and so is h.
  const double h0 = 0.1 * kH0;
  while (s.size() < n_background + n) {
    const std::array<double, 3> d{u(rng), u(rng), u(rng)};
    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] >= 1.0) continue;
    std::array<double, 3> x{};
    for (int a = 0; a < 3; ++a) x[a] = 0.03 * kSide[a] + radius * d[a];
    add_particle(s, x, h0 * (1.5 + 0.5 * u(rng)), 0.5 + 0.5 * (1.0 + u(rng)));
  }
}

void shift_open_set(ParticleSet& s) {
  for (int a = 0; a < 3; ++a)
    for (double& x : s.pos[a]) x += kOpenOrigin[a];
}

ParticleSet make_set(const Case& c, std::uint64_t seed = 12345) {
  ParticleSet s;
  s.box = Box{kSide, c.periodic};
  std::mt19937_64 rng(seed);
  if (c.distribution == Distribution::clustered) {
    add_spread(s, kNumParticles / 2, false, rng);
    add_clump(s, kNumParticles / 2, kNumParticles / 2, rng);
  } else {
    add_spread(s, kNumParticles, c.distribution == Distribution::near_boundary, rng);
  }
  if (!c.periodic) shift_open_set(s);
  return s;
}

Octree build_tree(const ParticleSet& s, std::uint32_t leaf_size) {
  Octree tree(leaf_size);
  tree.build(s.pos, s.h, s.mass, s.box);
  return tree;
}

Neighbour separation(const ParticleSet& s, const std::array<double, 3>& x, std::uint32_t j) {
  const double dx = s.box.wrap(x[0] - s.pos[0][j], 0);
  const double dy = s.box.wrap(x[1] - s.pos[1][j], 1);
  const double dz = s.box.wrap(x[2] - s.pos[2][j], 2);
  return {j, dx, dy, dz, dx * dx + dy * dy + dz * dz};
}

std::vector<Neighbour> brute_within(const ParticleSet& s, const std::array<double, 3>& x,
                                    double radius) {
  std::vector<Neighbour> out;
  for (std::uint32_t j = 0; j < s.size(); ++j) {
    const Neighbour n = separation(s, x, j);
    if (n.r2 < radius * radius) out.push_back(n);
  }
  return out;
}

std::vector<Neighbour> brute_symmetric(const ParticleSet& s, const std::array<double, 3>& x,
                                       double h_i) {
  std::vector<Neighbour> out;
  for (std::uint32_t j = 0; j < s.size(); ++j) {
    const Neighbour n = separation(s, x, j);
    const double hm = std::max(h_i, s.h[j]);
    if (n.r2 < hm * hm) out.push_back(n);
  }
  return out;
}

auto collector(std::vector<Neighbour>& out) {
  return [&out](std::uint32_t j, const Vec3& d, double r2) {
    out.push_back({j, d.x, d.y, d.z, r2});
  };
}

// The entries of a block selection, as the tree queries report them.
std::vector<Neighbour> listed(const NeighbourList& list) {
  std::vector<Neighbour> out;
  for (std::size_t k = 0; k < list.size(); ++k)
    out.push_back({list.index[k], list.dx[k], list.dy[k], list.dz[k], list.r2[k]});
  return out;
}

std::vector<Neighbour> sorted(std::vector<Neighbour> v) {
  std::sort(v.begin(), v.end(), [](const Neighbour& a, const Neighbour& b) { return a.j < b.j; });
  return v;
}

std::vector<Neighbour> tree_within(const Octree& t, const std::array<double, 3>& x, double r) {
  std::vector<Neighbour> out;
  t.for_each_within(x, r, collector(out));
  return sorted(out);
}

std::vector<Neighbour> tree_symmetric(const Octree& t, const std::array<double, 3>& x,
                                      double h_i) {
  std::vector<Neighbour> out;
  t.for_each_symmetric(x, h_i, collector(out));
  return sorted(out);
}

// Same index sets (each index once) and the same separations.
void expect_same(const std::vector<Neighbour>& tree, const std::vector<Neighbour>& brute,
                 const std::string& what) {
  ASSERT_EQ(tree.size(), brute.size()) << what;
  for (std::size_t k = 0; k < tree.size(); ++k) {
    ASSERT_EQ(tree[k].j, brute[k].j) << what;
    EXPECT_NEAR(tree[k].dx, brute[k].dx, kRoundoff) << what;
    EXPECT_NEAR(tree[k].dy, brute[k].dy, kRoundoff) << what;
    EXPECT_NEAR(tree[k].dz, brute[k].dz, kRoundoff) << what;
    EXPECT_NEAR(tree[k].r2, brute[k].r2, kRoundoff) << what;
  }
}

void expect_queries_match(const Octree& tree, const ParticleSet& s) {
  std::size_t total = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto x = s.x(i);
    const auto within = tree_within(tree, x, s.h[i]);
    expect_same(within, brute_within(s, x, s.h[i]), "within, particle " + std::to_string(i));
    expect_same(tree_symmetric(tree, x, s.h[i]), brute_symmetric(s, x, s.h[i]),
                "symmetric, particle " + std::to_string(i));
    if (::testing::Test::HasFatalFailure()) return;
    total += within.size();
  }
  // Guard against a vacuous comparison: the sets hold tens of neighbours per particle.
  EXPECT_GT(total, 10 * s.size());
}

std::string case_name(const Case& c) {
  const char* names[] = {"Uniform", "Clustered", "NearBoundary"};
  return std::string(names[static_cast<int>(c.distribution)]) + (c.periodic ? "Periodic" : "Open") +
         "Leaf" + std::to_string(c.leaf_size);
}

void PrintTo(const Case& c, std::ostream* os) { *os << case_name(c); }

class OctreeCase : public ::testing::TestWithParam<Case> {};

TEST_P(OctreeCase, BothQueriesMatchBruteForceAtParticles) {
  const ParticleSet s = make_set(GetParam());
  expect_queries_match(build_tree(s, GetParam().leaf_size), s);
}

// Arbitrary points (also outside the particles' bounding box for open boxes) and radii up to
// 0.24 < L_y / 2.
TEST_P(OctreeCase, WithinQueryMatchesBruteForceAtRandomPoints) {
  const ParticleSet s = make_set(GetParam());
  const Octree tree = build_tree(s, GetParam().leaf_size);
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int q = 0; q < 300; ++q) {
    std::array<double, 3> x{};
    for (int a = 0; a < 3; ++a) {
      x[a] = kSide[a] * (s.box.periodic ? u(rng) : 1.2 * u(rng) - 0.1);
      if (!s.box.periodic) x[a] += kOpenOrigin[a];
    }
    const double r = 0.24 * u(rng);
    expect_same(tree_within(tree, x, r), brute_within(s, x, r), "point " + std::to_string(q));
    if (HasFatalFailure()) return;
  }
}

// The leaf-chunk blocks of the neighbour loops (leaf_groups.hpp): each particle's scan of its
// chunk's block finds the brute-force neighbours, with the same separations, for the gather radius
// h_i and for the symmetric search. Every particle is in `which`, grouped by its leaf.
void expect_leaf_chunk_blocks_match(const Octree& tree, const ParticleSet& s) {
  std::vector<std::uint32_t> all(s.size());
  std::iota(all.begin(), all.end(), 0u);
  const LeafGroups groups = group_by_leaf(tree, all);
  ASSERT_EQ(groups.members.size(), s.size());
  LeafScratch scratch;
  NeighbourList list;
  const auto h_of = [&s](std::uint32_t i) { return s.h[i]; };
  std::size_t total = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for_each_leaf_chunk<false>(tree, s.pos, groups.leaf[g], groups.of(g), h_of, scratch,
                               [&](std::span<const std::uint32_t> chunk, const NeighbourBlock& b) {
                                 for (const std::uint32_t i : chunk) {
                                   select_within(s.box, b, s.x(i), s.h[i], list);
                                   const std::vector<Neighbour> out = listed(list);
                                   expect_same(sorted(out), brute_within(s, s.x(i), s.h[i]),
                                               "within, particle " + std::to_string(i));
                                   total += out.size();
                                 }
                               });
    for_each_leaf_chunk<true>(tree, s.pos, groups.leaf[g], groups.of(g), h_of, scratch,
                              [&](std::span<const std::uint32_t> chunk, const NeighbourBlock& b) {
                                for (const std::uint32_t i : chunk) {
                                  select_symmetric(s.box, b, s.x(i), s.h[i], list);
                                  expect_same(sorted(listed(list)), brute_symmetric(s, s.x(i), s.h[i]),
                                              "symmetric, particle " + std::to_string(i));
                                }
                              });
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(total, 10 * s.size());  // not vacuous: tens of neighbours per particle
}

TEST_P(OctreeCase, LeafChunkBlocksHoldEveryNeighbour) {
  const ParticleSet s = make_set(GetParam());
  expect_leaf_chunk_blocks_match(build_tree(s, GetParam().leaf_size), s);
}

TEST_P(OctreeCase, OrderIsAPermutation) {
  const ParticleSet s = make_set(GetParam());
  const Octree tree = build_tree(s, GetParam().leaf_size);
  std::vector<std::uint32_t> order(tree.order().begin(), tree.order().end());
  std::sort(order.begin(), order.end());
  std::vector<std::uint32_t> identity(s.size());
  std::iota(identity.begin(), identity.end(), 0u);
  EXPECT_EQ(order, identity);
}

// Direct sums over all particles are accurate to N eps ~ 3e-13 relative (worst case); the tree
// sums through <= 12 leaf terms and <= 21 levels of <= 8 children. 1e-12 covers both.
constexpr double kSumTolerance = 1e-12;

TEST_P(OctreeCase, RootMomentsAreTotalMassAndCentreOfMass) {
  const ParticleSet s = make_set(GetParam());
  const Octree tree = build_tree(s, GetParam().leaf_size);
  ASSERT_FALSE(tree.nodes().empty());
  const OctreeCell& root = tree.cells()[0];
  const double total = std::accumulate(s.mass.begin(), s.mass.end(), 0.0);
  EXPECT_NEAR(root.mass, total, kSumTolerance * total);
  for (int a = 0; a < 3; ++a) {
    double moment = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      moment += s.mass[i] * s.pos[a][i];
      scale += s.mass[i] * std::abs(s.pos[a][i]);
    }
    EXPECT_NEAR(root.centre_of_mass[a], moment / total, kSumTolerance * scale / total);
  }
  const OctreeNode& node = tree.nodes()[0];
  EXPECT_EQ(node.begin, 0u);
  EXPECT_EQ(node.end, s.size());
  EXPECT_EQ(node.next, tree.nodes().size());
}

// The children of node i tile its particle range in order and end where i's subtree ends.
void expect_children_tile_range(const Octree& tree, std::uint32_t i) {
  const auto nodes = tree.nodes();
  const OctreeNode& node = nodes[i];
  if (node.leaf) {
    EXPECT_EQ(node.next, i + 1);
    // Only cells at the key resolution (2^-21 of the root) may hold more than a leaf's worth.
    if (node.end - node.begin > tree.max_leaf_size()) {
      EXPECT_EQ(tree.cells()[i].half_width, std::ldexp(tree.cells()[0].half_width, -21));
    }
    return;
  }
  std::uint32_t expected_begin = node.begin, c = i + 1;
  for (; c < node.next; c = nodes[c].next) {
    EXPECT_EQ(nodes[c].begin, expected_begin);
    expected_begin = nodes[c].end;
  }
  EXPECT_EQ(expected_begin, node.end);
  EXPECT_EQ(c, node.next);
}

// Bounding box tight and containing, h_max exact, mass sum, and all particles inside the cell.
void expect_node_summarises_particles(const Octree& tree, const ParticleSet& s, std::uint32_t i) {
  const OctreeNode& node = tree.nodes()[i];
  const OctreeCell& cell = tree.cells()[i];
  const auto order = tree.order();
  double mass = 0.0, h_max = 0.0;
  for (int a = 0; a < 3; ++a) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::uint32_t k = node.begin; k < node.end; ++k) {
      const double x = s.pos[a][order[k]];
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      EXPECT_LE(std::abs(x - cell.centre[a]), cell.half_width + kRoundoff);
    }
    EXPECT_NEAR(node.box_centre[a] - node.box_half[a], lo, kRoundoff);
    EXPECT_NEAR(node.box_centre[a] + node.box_half[a], hi, kRoundoff);
    EXPECT_GE(cell.centre_of_mass[a], lo - kRoundoff);
    EXPECT_LE(cell.centre_of_mass[a], hi + kRoundoff);
  }
  for (std::uint32_t k = node.begin; k < node.end; ++k) {
    mass += s.mass[order[k]];
    h_max = std::max(h_max, s.h[order[k]]);
  }
  EXPECT_NEAR(cell.mass, mass, kSumTolerance * mass);
  EXPECT_EQ(node.h_max, h_max);
  // The support spheres' box: the same roundings (x - h, x + h) as the tree's, so exact.
  for (int a = 0; a < 3; ++a) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::uint32_t k = node.begin; k < node.end; ++k) {
      lo = std::min(lo, s.pos[a][order[k]] - s.h[order[k]]);
      hi = std::max(hi, s.pos[a][order[k]] + s.h[order[k]]);
    }
    EXPECT_EQ(tree.spheres()[i].lo[a], lo);
    EXPECT_EQ(tree.spheres()[i].hi[a], hi);
  }
}

void expect_nodes_consistent(const Octree& tree, const ParticleSet& s) {
  for (std::uint32_t i = 0; i < tree.nodes().size(); ++i) {
    expect_children_tile_range(tree, i);
    expect_node_summarises_particles(tree, s, i);
    if (::testing::Test::HasFailure()) return;
  }
}

TEST_P(OctreeCase, EveryNodeSummarisesItsParticles) {
  const ParticleSet s = make_set(GetParam());
  expect_nodes_consistent(build_tree(s, GetParam().leaf_size), s);
}

TEST_P(OctreeCase, RefreshHUpdatesSymmetricSearch) {
  ParticleSet s = make_set(GetParam());
  Octree tree = build_tree(s, GetParam().leaf_size);
  // New h over a wider (3x) range, including values larger than any before.
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& h : s.h) h = 0.07 + 0.15 * u(rng);
  tree.refresh_h(s.h);
  expect_nodes_consistent(tree, s);
  expect_queries_match(tree, s);
}

// A step's density loop changes the h of its active particles only: refreshing their leaves and
// those leaves' ancestors must give every node the h_max and support spheres of a full refresh,
// bit for bit (both take the same maxima in the same order).
TEST_P(OctreeCase, RefreshOfTheChangedParticlesEqualsAFullRefresh) {
  ParticleSet s = make_set(GetParam());
  Octree full = build_tree(s, GetParam().leaf_size);
  Octree partial = full;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::uint32_t> changed;
  for (std::uint32_t i = 0; i < s.size(); ++i)
    if (u(rng) < 0.03) {  // larger and smaller h than before
      s.h[i] *= 0.3 + 2.0 * u(rng);
      changed.push_back(i);
    }
  ASSERT_FALSE(changed.empty());
  full.refresh_h(s.h);
  partial.refresh_h(s.h, changed);
  for (std::size_t i = 0; i < full.nodes().size(); ++i) {
    ASSERT_EQ(partial.nodes()[i].h_max, full.nodes()[i].h_max) << "node " << i;
    ASSERT_EQ(partial.spheres()[i].lo, full.spheres()[i].lo) << "node " << i;
    ASSERT_EQ(partial.spheres()[i].hi, full.spheres()[i].hi) << "node " << i;
  }
  expect_nodes_consistent(partial, s);
  expect_queries_match(partial, s);
}

// A steep gradient of h across the set (from 0.2 h0 at one corner of the box to 2.4 h0 < L_y / 2
// at the opposite one, as in a collapsing cloud whose outskirts have the largest h): most nodes near
// small-h targets hold a large h_max on their far side, the case where the symmetric gathers
// skip nodes by their support spheres (NodeSpheres). The blocks must still hold every neighbour.
TEST_P(OctreeCase, LeafChunkBlocksHoldEveryNeighbourUnderAnHGradient) {
  ParticleSet s = make_set(GetParam());
  Octree tree = build_tree(s, GetParam().leaf_size);
  const std::array<double, 3> lo = s.box.periodic ? std::array<double, 3>{} : kOpenOrigin;
  for (std::size_t i = 0; i < s.size(); ++i) {
    double f = 0.0;
    for (int a = 0; a < 3; ++a) f += (s.pos[a][i] - lo[a]) / kSide[a] / 3.0;
    s.h[i] = kH0 * (0.2 + 2.2 * f * f);
  }
  tree.refresh_h(s.h);
  expect_nodes_consistent(tree, s);
  expect_leaf_chunk_blocks_match(tree, s);
}

// The driver permutes the particle arrays into tree order; after relabelling, indices refer to
// the permuted arrays.
TEST_P(OctreeCase, RelabelAfterPermutationMatchesBruteForce) {
  ParticleSet s = make_set(GetParam());
  Octree tree = build_tree(s, GetParam().leaf_size);
  const std::vector<std::uint32_t> order(tree.order().begin(), tree.order().end());
  auto permute = [&order](std::vector<double>& v) {
    std::vector<double> out(v.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
    v.swap(out);
  };
  for (auto& p : s.pos) permute(p);
  permute(s.h);
  permute(s.mass);
  tree.relabel_in_tree_order();
  for (std::uint32_t k = 0; k < tree.order().size(); ++k) ASSERT_EQ(tree.order()[k], k);
  expect_queries_match(tree, s);
}

// Queries from several threads at once give exactly the serial results.
TEST_P(OctreeCase, ThreadedQueriesEqualSerial) {
  const ParticleSet s = make_set(GetParam());
  const Octree tree = build_tree(s, GetParam().leaf_size);
  const auto n = static_cast<std::int64_t>(s.size());
  std::vector<std::vector<Neighbour>> within(s.size()), symmetric(s.size());
#pragma omp parallel for num_threads(4) schedule(dynamic, 7)
  for (std::int64_t i = 0; i < n; ++i) {
    within[i] = tree_within(tree, s.x(i), s.h[i]);
    symmetric[i] = tree_symmetric(tree, s.x(i), s.h[i]);
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto w = tree_within(tree, s.x(i), s.h[i]);
    const auto y = tree_symmetric(tree, s.x(i), s.h[i]);
    ASSERT_EQ(w.size(), within[i].size());
    ASSERT_EQ(y.size(), symmetric[i].size());
    for (std::size_t k = 0; k < w.size(); ++k) EXPECT_EQ(w[k].r2, within[i][k].r2);
    for (std::size_t k = 0; k < y.size(); ++k) EXPECT_EQ(y[k].r2, symmetric[i][k].r2);
  }
}

// By construction h_i lies strictly between the k-th and (k+1)-th neighbour distances, so a
// brute-force count of particles with r < h_i gives exactly k = round(num_ngb).
TEST_P(OctreeCase, GuessedSmoothingLengthsEncloseNumNgb) {
  const ParticleSet s = make_set(GetParam());
  const Octree tree = build_tree(s, GetParam().leaf_size);
  const auto h = guess_smoothing_lengths(tree, s.pos, 32.2);
  ASSERT_EQ(h.size(), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_EQ(brute_within(s, s.x(i), h[i]).size(), 32u) << "particle " << i;
  }
}


std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (auto d : {Distribution::uniform, Distribution::clustered, Distribution::near_boundary})
    for (bool periodic : {true, false})
      for (std::uint32_t leaf : {4u, Octree::default_max_leaf_size})
        cases.push_back({d, periodic, leaf});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Sets, OctreeCase, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return case_name(info.param);
                         });

TEST(MortonKey, InterleavesBitsWithXMostSignificant) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::uint32_t> u(0, morton_grid_size - 1);
  for (int t = 0; t < 1000; ++t) {
    const std::array<std::uint32_t, 3> g{u(rng), u(rng), u(rng)};
    std::uint64_t expected = 0;
    for (int b = 0; b < morton_bits_per_axis; ++b)
      for (int a = 0; a < 3; ++a)
        expected |= static_cast<std::uint64_t>((g[a] >> b) & 1u) << (3 * b + 2 - a);
    const std::uint64_t key = morton_key(g[0], g[1], g[2]);
    ASSERT_EQ(key, expected);
    // The root's child octant holds the top bit of each axis.
    EXPECT_EQ(morton_octant(key, 0), (g[0] >> 20) << 2 | (g[1] >> 20) << 1 | (g[2] >> 20));
  }
}

TEST(MortonKey, GridIndexClampsOutOfRangeCoordinates) {
  EXPECT_EQ(morton_grid_index(-0.1, 0.0, morton_grid_size), 0u);
  EXPECT_EQ(morton_grid_index(1.0, 0.0, morton_grid_size), morton_grid_size - 1);
  EXPECT_EQ(morton_grid_index(std::numeric_limits<double>::quiet_NaN(), 0.0, morton_grid_size), 0u);
  EXPECT_EQ(morton_grid_index(0.5, 0.0, morton_grid_size), morton_grid_size / 2);
}

TEST(Octree, EmptyTreeHasNoNodesAndFindsNothing) {
  Octree tree;
  const Vec3Field pos;
  tree.build(pos, {}, {}, Box{{1.0, 1.0, 1.0}, true});
  EXPECT_TRUE(tree.nodes().empty());
  EXPECT_TRUE(tree.order().empty());
  int calls = 0;
  tree.for_each_within({0.5, 0.5, 0.5}, 1.0, [&calls](auto...) { ++calls; });
  tree.for_each_symmetric({0.5, 0.5, 0.5}, 1.0, [&calls](auto...) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(guess_smoothing_lengths(tree, pos, 32.0).empty());
}

// 40 coincident particles cannot be separated by keys: they end in one leaf at maximum depth.
TEST(Octree, CoincidentParticlesAreAllFound) {
  ParticleSet s;
  s.box = Box{{1.0, 1.0, 1.0}, false};
  for (int i = 0; i < 40; ++i) add_particle(s, {0.25, 0.5, 0.75}, 0.1, 1.0);
  add_particle(s, {0.9, 0.1, 0.2}, 0.1, 1.0);
  const Octree tree = build_tree(s, 4);
  EXPECT_EQ(tree_within(tree, {0.25, 0.5, 0.75}, 1e-9).size(), 40u);
  expect_nodes_consistent(tree, s);
  expect_queries_match(tree, s);
}

// With fewer particles than num_ngb every particle's h encloses all of them.
TEST(Octree, GuessWithTooFewParticlesEnclosesAll) {
  ParticleSet s;
  s.box = Box{{1.0, 1.0, 1.0}, true};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20; ++i) add_particle(s, {u(rng), u(rng), u(rng)}, 0.1, 1.0);
  const Octree tree = build_tree(s, 4);
  const auto h = guess_smoothing_lengths(tree, s.pos, 64.0);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(brute_within(s, s.x(i), h[i]).size(), 20u);
}

TEST(Octree, MismatchedArrayLengthsThrow) {
  Octree tree;
  const Vec3Field pos{std::vector<double>(3), std::vector<double>(3), std::vector<double>(3)};
  const std::vector<double> h(3), mass(2);
  EXPECT_THROW(tree.build(pos, h, mass, Box{}), std::invalid_argument);
  tree.build(pos, h, h, Box{});
  EXPECT_THROW(tree.refresh_h(mass), std::invalid_argument);
}

}  // namespace
}  // namespace psph
