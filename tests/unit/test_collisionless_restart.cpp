// Collisionless particles in restart files (restart_file.hpp, /Collisionless): every field and
// step comes back bit for bit, through one file and through a set read whole; a type outside 1-5
// is one InputError line.
#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <set>
#include <string>

#include "psph/app/restart_file.hpp"
#include "psph/app/restart_set.hpp"
#include "test_restart_fixtures.hpp"

using namespace psph;
using namespace psph::test;

namespace {

// Bit patterns of every kind in the reals, types 1-5, distinct IDs.
Collisionless random_collisionless(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Collisionless c;
  hold_optional_fields(c, OptionalFields::all());
  c.resize(n);
  c.for_each_field([&](auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    if constexpr (std::is_same_v<T, double>)
      for (auto& x : field) x = std::bit_cast<double>(static_cast<std::uint64_t>(rng()));
  });
  for (std::size_t i = 0; i < n; ++i) {
    c.id[i] = 5000 + 3 * i;
    c.type[i] = static_cast<std::uint8_t>(1 + i % 5);
  }
  return c;
}

void expect_same(const Collisionless& a, const Collisionless& b) {
  ASSERT_EQ(a.size(), b.size());
  std::vector<std::vector<std::uint64_t>> bits_a, bits_b;
  const auto collect = [](std::vector<std::vector<std::uint64_t>>& out) {
    return [&out](const auto& field) {
      std::vector<std::uint64_t> bits;
      for (const auto x : field) {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, double>)
          bits.push_back(std::bit_cast<std::uint64_t>(x));
        else
          bits.push_back(x);
      }
      out.push_back(bits);
    };
  };
  a.for_each_field(collect(bits_a));
  b.for_each_field(collect(bits_b));
  EXPECT_EQ(bits_a, bits_b);  // NaN payloads, signed zeros and subnormals included
}

class CollisionlessRestart : public RestartTest {
 protected:
  void write(const fs::path& file) const {
    DomainState one_rank;  // as a one-rank run saves it: no halo
    one_rank.halo_margin = 1.1;
    write_restart_file(file, sample_header(p_, 1, 0, p_.size()), sample_run(p_), p_, steps_, 0,
                       p_.size(), one_rank, {}, c_, c_steps_);
  }
  Particles p_ = random_state(6, 1);
  ParticleSteps steps_ = random_steps(6, 2);
  Collisionless c_ = random_collisionless(23, 3);
  ParticleSteps c_steps_ = random_steps(23, 4);
};

}  // namespace

TEST(CollisionlessFieldNames, NameEveryVisitedFieldOnce) {
  Collisionless c;
  hold_optional_fields(c, OptionalFields::all());
  std::size_t visited = 0;
  c.for_each_field([&](auto&) { ++visited; });
  EXPECT_EQ(visited, Collisionless::field_names.size());
  const std::set<std::string> unique(Collisionless::field_names.begin(),
                                     Collisionless::field_names.end());
  EXPECT_EQ(unique.size(), Collisionless::field_names.size());
}

TEST_F(CollisionlessRestart, RoundTripIsBitwise) {
  write(dir_ / "restart.0");
  Collisionless c;
  ParticleSteps s;
  RestartFileReader(dir_ / "restart.0").append_collisionless(c, s);
  expect_same(c, c_);
  EXPECT_EQ(s.bin, c_steps_.bin);
  EXPECT_EQ(s.begin, c_steps_.begin);
  EXPECT_EQ(s.end, c_steps_.end);
}

TEST_F(CollisionlessRestart, ASetReadWholeCarriesThem) {
  begin_restart_set(dir_);
  write(new_restart_dir(dir_) / "restart.0");
  commit_restart_set(dir_);
  for (const int ranks : {1, 2}) {  // its own rank count, and another (read whole)
    const RestartSet set = read_restart_set(dir_ / "restart", 0, ranks);
    expect_same(set.collisionless, c_);
    EXPECT_EQ(set.collisionless_steps.end, c_steps_.end);
  }
}

TEST_F(CollisionlessRestart, RefusesATypeBeyondFive) {
  c_.type[7] = 6;
  write(dir_ / "restart.0");
  const std::string message = input_error_of([&] {
    Collisionless c;
    ParticleSteps s;
    RestartFileReader(dir_ / "restart.0").append_collisionless(c, s);
  });
  EXPECT_EQ(message.rfind((dir_ / "restart.0").string() + ": /Collisionless/type: row 7", 0), 0u)
      << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}
