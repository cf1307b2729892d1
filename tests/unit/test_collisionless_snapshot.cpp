// Collisionless particles in snapshots (snapshot_writer.hpp): one /PartType<k> per type present,
// each in its own ParticleIDs order, counted per type in the Header, with the gas's dataset names
// and unit attributes; read back as initial conditions bit for bit (the IC reader's types 1-5).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "psph/core/collisionless.hpp"
#include "psph/io/initial_conditions.hpp"
#include "psph/io/snapshot_writer.hpp"
#include "test_snapshot_fixtures.hpp"

using namespace psph;
using namespace psph::test;

namespace {

// Types 4 and 1 interleaved, IDs descending (so that ID order is not the array order), random
// values; IDs above the gas's (1000 + 7 i).
Collisionless mixed_types(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1e3, 1e3);
  Collisionless c;
  hold_optional_fields(c, OptionalFields::all());
  c.resize(n);
  c.for_each_field([&](auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    if constexpr (std::is_same_v<T, double>)
      for (auto& x : field) x = uniform(rng);
  });
  for (std::size_t i = 0; i < n; ++i) {
    c.id[i] = 100000 - 13 * i;
    c.type[i] = i % 3 == 0 ? 4 : 1;
    c.mass[i] = 1.0 + std::abs(c.mass[i]);
  }
  return c;
}

// The particles of type t sorted by ID.
Collisionless sorted_of_type(const Collisionless& c, int t) {
  Collisionless of = c.of_type(t);
  std::vector<std::size_t> order(of.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return of.id[a] < of.id[b]; });
  return of.select(order);
}

SnapshotInfo gravity_info() {
  SnapshotInfo info = test_info();
  info.write_potential = true;
  return info;
}

}  // namespace

TEST_F(SnapshotTest, CollisionlessTypesHaveGroupsAndCountsOfTheirOwn) {
  const Particles gas = random_particles(10, 1);
  const Collisionless c = mixed_types(30, 2);
  write_snapshot(dir_ / "snap.hdf5", gas, c, gravity_info());
  const Opened f(dir_ / "snap.hdf5");
  const std::vector<double> counts{10, 20, 0, 0, 10, 0};
  EXPECT_EQ(attr_doubles(f.file, "/Header", "NumPart_ThisFile"), counts);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "NumPart_Total"), counts);
  for (const char* absent : {"/PartType2", "/PartType3", "/PartType5"})
    EXPECT_FALSE(has_link(f.file, absent)) << absent;
  const std::vector<std::string> datasets{"Coordinates", "Masses", "ParticleIDs", "Potential",
                                          "Velocities"};
  for (const int t : {1, 4}) {
    const std::string g = "/PartType" + std::to_string(t);
    EXPECT_EQ(member_names(f.file, g.c_str()), datasets) << g;
    const Collisionless want = sorted_of_type(c, t);
    EXPECT_TRUE(bitwise_equal(dataset_doubles(f.file, g + "/Masses"), want.mass));
    EXPECT_TRUE(bitwise_equal(dataset_doubles(f.file, g + "/Potential"), want.potential));
    std::vector<double> ids(want.id.begin(), want.id.end());
    EXPECT_EQ(dataset_doubles(f.file, g + "/ParticleIDs"), ids);
    // The same unit attributes as the gas's dataset of that name.
    for (const char* name : {"Coordinates", "Velocities", "Masses", "Potential"}) {
      const std::string gas_set = std::string("/PartType0/") + name, set = g + "/" + name;
      EXPECT_EQ(attr_doubles(f.file, set.c_str(), "CGSConversionFactor"),
                attr_doubles(f.file, gas_set.c_str(), "CGSConversionFactor")) << set;
      EXPECT_EQ(attr_string(f.file, set.c_str(), "VarDescription"),
                attr_string(f.file, gas_set.c_str(), "VarDescription")) << set;
    }
  }
}

TEST_F(SnapshotTest, CollisionlessRoundTripThroughIcReaderIsBitwise) {
  const Collisionless c = mixed_types(25, 3);
  for (const bool with_gas : {true, false}) {
    const Particles gas = random_particles(with_gas ? 7 : 0, 4);
    const fs::path file = dir_ / (with_gas ? "mixed.hdf5" : "nbody.hdf5");
    write_snapshot(file, gas, c, gravity_info());
    const Opened f(file);
    EXPECT_EQ(has_link(f.file, "/PartType0"), with_gas);  // no empty gas group beside others
    const InitialConditions ic = read_initial_conditions(file.string());
    EXPECT_EQ(ic.particles.size(), gas.size());
    Collisionless want = sorted_of_type(c, 1);  // types in order, each by ID
    want.append(sorted_of_type(c, 4));
    ASSERT_EQ(ic.collisionless.size(), want.size());
    EXPECT_EQ(ic.collisionless.id, want.id);
    EXPECT_EQ(ic.collisionless.type, want.type);
    EXPECT_TRUE(bitwise_equal(ic.collisionless.mass, want.mass));
    for (int a = 0; a < 3; ++a) {
      EXPECT_TRUE(bitwise_equal(ic.collisionless.pos[a], want.pos[a]));
      EXPECT_TRUE(bitwise_equal(ic.collisionless.vel[a], want.vel[a]));
    }
  }
}
