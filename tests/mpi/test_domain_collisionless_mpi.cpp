// The domain layer's decomposition of gas and collisionless particles together (run by ctest
// under mpirun): one Peano-Hilbert cut for both, chosen on their joint cost, every collisionless
// record (fields and step state) moved intact and once to the rank of its key; the exchange
// checks of the collisionless rows (a fault named as theirs), and keep_slice of a set every rank
// holds alike.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "psph/core/error.hpp"
#include "psph/domain/domain.hpp"
#include "psph/domain/peano_hilbert.hpp"

namespace psph {
namespace {

const Box unit_box{{1.0, 1.0, 1.0}, true};

struct World {
  int rank = 0, size = 1;
  World() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
};

// A value of field f of the particle with this ID, so that a record can be checked after its
// journey whatever rank and index it ends at.
double tag(std::uint64_t id, int f) { return static_cast<double>(id) * 1e-3 + f; }

// n collisionless particles on rank `holder` only, IDs from first_id, in a Hernquist-like
// clump about (0.3, 0.3, 0.3) (equal counts are not equal volumes), types 1 and 4 alternating,
// every other field a tag of the ID, steps too.
Collisionless clump(int rank, int holder, std::size_t n, std::uint64_t first_id,
                    ParticleSteps& steps) {
  Collisionless c;
  steps.resize(0);
  if (rank != holder) return c;
  c.resize(n);
  steps.resize(n);
  std::mt19937_64 rng(first_id);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t id = first_id + i;
    c.id[i] = id;
    c.type[i] = i % 2 == 0 ? 1 : 4;
    for (int a = 0; a < 3; ++a) {
      c.pos[a][i] = 0.3 + 0.25 * std::pow(u(rng), 3.0) * (u(rng) < 0.5 ? -1.0 : 1.0);
      c.vel[a][i] = tag(id, a);
      c.acc[a][i] = tag(id, 3 + a);
    }
    c.mass[i] = 1.0 + tag(id, 6);
    c.potential[i] = -tag(id, 7);
    c.grav_acc_old[i] = tag(id, 8);
    steps.bin[i] = static_cast<int>(id % 7);
    steps.begin[i] = id;
    steps.end[i] = 2 * id;
  }
  return c;
}

// Gas spread evenly over the box, on rank `holder` only, IDs 1..n.
Particles gas(int rank, int holder, std::size_t n, ParticleSteps& steps) {
  Particles p;
  if (rank == holder) p.resize(n);
  steps.resize(p.size());
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.id[i] = i + 1;
    for (int a = 0; a < 3; ++a) p.pos[a][i] = u(rng);
    p.mass[i] = 1.0;
    p.h[i] = 0.05;
  }
  return p;
}

std::vector<PHKey> keys_of(const Vec3Field& pos, std::size_t n) {
  return peano_hilbert_keys(pos, n, {0.0, 0.0, 0.0}, unit_box.size);
}

// [lowest, highest] key of this rank's particles of both sets ((max, 0) if none), of every rank.
std::vector<std::array<PHKey, 2>> key_ranges(const Particles& p, const Collisionless& c,
                                             int ranks) {
  std::array<PHKey, 2> mine{~PHKey{0}, 0};
  std::vector<PHKey> keys = keys_of(p.pos, p.size());
  const std::vector<PHKey> more = keys_of(c.pos, c.size());
  keys.insert(keys.end(), more.begin(), more.end());
  for (const PHKey k : keys) mine = {std::min(mine[0], k), std::max(mine[1], k)};
  std::vector<std::array<PHKey, 2>> all(ranks);
  MPI_Allgather(&mine, 2, MPI_UINT64_T, all.data(), 2, MPI_UINT64_T, MPI_COMM_WORLD);
  return all;
}

TEST(DomainCollisionlessMpi, BothSetsAreCutIntoTheSameOrderedSegmentsOfEqualCount) {
  const World w;
  Domain domain(MPI_COMM_WORLD);
  ParticleSteps steps, c_steps;
  Particles p = gas(w.rank, 0, 6000, steps);
  Collisionless c = clump(w.rank, w.size - 1, 14000, 100000, c_steps);
  domain.decompose(p, steps, unit_box, {}, {.particles = &c, .steps = &c_steps, .cost = {}});
  EXPECT_EQ(domain.sum(static_cast<long long>(p.size())), 6000);
  EXPECT_EQ(domain.sum(static_cast<long long>(c.size())), 14000);
  if (w.size > 1) {  // (one rank: decompose does nothing)
    EXPECT_EQ(domain.owned(), p.size());
  }
  // One segment per rank for both sets: the key ranges of the ranks do not overlap.
  const auto all = key_ranges(p, c, w.size);
  for (int q = 0; q + 1 < w.size; ++q)
    if (all[q][1] != 0 && all[q + 1][0] != ~PHKey{0}) {
      EXPECT_LT(all[q][1], all[q + 1][0]);
    }
  // The cut is made on the count of both together: every rank holds 20000 / ranks particles to
  // within the refined splitters' one particle (decomposition.hpp); 1e-3 allowed. The gas alone
  // (spread evenly, the clump's 14000 in a corner) is then far from equal counts: a cut that
  // ignored the collisionless particles would have balanced it instead.
  const std::vector<double> ones(p.size(), 1.0), c_ones(c.size(), 1.0);
  EXPECT_LE(domain.imbalance(ones, c_ones), 1.001);
  if (w.size > 1) {
    EXPECT_GT(domain.imbalance(ones), 1.2);
  }
}

TEST(DomainCollisionlessMpi, EveryCollisionlessRecordArrivesWholeAndOnce) {
  const World w;
  Domain domain(MPI_COMM_WORLD);
  ParticleSteps steps, c_steps;
  Particles p = gas(w.rank, 0, 3000, steps);
  Collisionless c = clump(w.rank, 0, 5000, 100000, c_steps);
  domain.decompose(p, steps, unit_box, {}, {.particles = &c, .steps = &c_steps, .cost = {}});
  ASSERT_EQ(c_steps.size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::uint64_t id = c.id[i];
    ASSERT_EQ(c.type[i], (id - 100000) % 2 == 0 ? 1 : 4) << id;
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(c.vel[a][i], tag(id, a)) << id;
      ASSERT_EQ(c.acc[a][i], tag(id, 3 + a)) << id;
    }
    ASSERT_EQ(c.mass[i], 1.0 + tag(id, 6)) << id;
    ASSERT_EQ(c.potential[i], -tag(id, 7)) << id;
    ASSERT_EQ(c.grav_acc_old[i], tag(id, 8)) << id;
    ASSERT_EQ(c_steps.bin[i], static_cast<int>(id % 7)) << id;
    ASSERT_EQ(c_steps.begin[i], id) << id;
    ASSERT_EQ(c_steps.end[i], 2 * id) << id;
  }
  // Every ID once over all ranks.
  long long id_sum = 0;
  for (const std::uint64_t id : c.id) id_sum += static_cast<long long>(id - 100000);
  EXPECT_EQ(domain.sum(id_sum), 5000LL * 4999 / 2);
}

// A cost that moved (the collisionless particles of the lowest rank 20 times dearer): the
// imbalance of the joint cost exceeds the limit, rebalance() moves both sets and meets it.
TEST(DomainCollisionlessMpi, RebalanceOnTheJointCostMovesBothSets) {
  const World w;
  if (w.size < 2) GTEST_SKIP() << "needs 2 ranks";
  Domain domain(MPI_COMM_WORLD, {.imbalance_limit = 1.1});
  ParticleSteps steps, c_steps;
  Particles p = gas(w.rank, 0, 4000, steps);
  Collisionless c = clump(w.rank, 0, 8000, 100000, c_steps);
  domain.decompose(p, steps, unit_box, {}, {.particles = &c, .steps = &c_steps, .cost = {}});
  // The cost travels with the record: the step state's bin carries it.
  for (std::size_t i = 0; i < c.size(); ++i) c_steps.bin[i] = w.rank == 0 ? 20 : 1;
  const auto cost_of = [](const ParticleSteps& s) {
    return std::vector<double>(s.bin.begin(), s.bin.end());
  };
  const std::vector<double> gas_cost(p.size(), 1.0);
  EXPECT_GT(domain.imbalance(gas_cost, cost_of(c_steps)), 1.1);
  const std::vector<double> c_cost = cost_of(c_steps);
  EXPECT_TRUE(domain.rebalance(p, steps, unit_box, gas_cost,
                               {.particles = &c, .steps = &c_steps, .cost = c_cost}));
  EXPECT_EQ(domain.sum(static_cast<long long>(c.size())), 8000);
  EXPECT_EQ(domain.sum(static_cast<long long>(p.size())), 4000);
  EXPECT_LE(domain.imbalance(std::vector<double>(p.size(), 1.0), cost_of(c_steps)), 1.1);
}

// Only collisionless particles move (no gas anywhere), so a fault in their exchange is theirs.
TEST(DomainCollisionlessMpi, LostCollisionlessRecordIsARunErrorNamingTheRanks) {
  const World w;
  if (w.size < 2) GTEST_SKIP() << "needs 2 ranks";
  Domain domain(MPI_COMM_WORLD);
  ParticleSteps steps, c_steps;
  Particles p;
  Collisionless c = clump(w.rank, 0, 3000, 100000, c_steps);
  domain.set_exchange_fault(
      ExchangeFault{.from = 0, .to = 1, .kind = ExchangeFault::Kind::drop_record});
  try {
    domain.decompose(p, steps, unit_box, {}, {.particles = &c, .steps = &c_steps, .cost = {}});
    FAIL() << "the exchange fault went unnoticed";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("collisionless particle exchange"), std::string::npos) << what;
    EXPECT_NE(what.find("rank 0 sent rank 1"), std::string::npos) << what;
    EXPECT_NE(what.find("3000 particles before, 2999 after"), std::string::npos) << what;
  }
}

TEST(DomainCollisionlessMpi, KeepSliceKeepsOneShareOfEach) {
  const World w;
  Domain domain(MPI_COMM_WORLD);
  ParticleSteps c_steps;
  Collisionless c = clump(0, 0, 1001, 100000, c_steps);  // every rank holds all
  domain.keep_slice(c, c_steps);
  const std::size_t first = 1001 * w.rank / w.size, end = 1001 * (w.rank + 1) / w.size;
  ASSERT_EQ(c.size(), end - first);
  ASSERT_EQ(c_steps.size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c.id[i], 100000 + first + i);
    EXPECT_EQ(c_steps.end[i], 2 * c.id[i]);
  }
  EXPECT_EQ(domain.sum(static_cast<long long>(c.size())), 1001);
}

}  // namespace
}  // namespace psph
