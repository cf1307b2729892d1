// check_particle_state: a sound state passes; NaN/Inf in any double field, h <= 0, mass <= 0,
// A <= 0 or u <= 0 throws one RunError line naming step, time, particle ID and field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "psph/app/state_check.hpp"
#include "psph/core/error.hpp"

using namespace psph;

namespace {

constexpr std::size_t n = 8;
constexpr long step = 42;
constexpr double time_now = 0.125;  // printed exactly by the shortest round-trip format
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Every double field 1 + i/10 (finite, positive), IDs 100 + i so that IDs differ from indices.
Particles sound_state() {
  Particles p;
  hold_optional_fields(p, OptionalFields::all());
  p.resize(n);
  std::iota(p.id.begin(), p.id.end(), std::uint64_t{100});
  p.for_each_field([](auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    if constexpr (std::is_same_v<T, double>)
      for (std::size_t i = 0; i < field.size(); ++i) field[i] = 1.0 + 0.1 * static_cast<double>(i);
  });
  return p;
}

std::vector<std::uint32_t> every(const Particles& p) {
  std::vector<std::uint32_t> idx(p.size());
  std::iota(idx.begin(), idx.end(), 0u);
  return idx;
}

// The RunError message of the check, or "" when it passes.
std::string message_of(const Particles& p, const std::vector<std::uint32_t>& idx) {
  try {
    check_particle_state(p, idx, step, time_now);
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}

void expect_names(const std::string& msg, std::uint64_t id, const std::string& field) {
  SCOPED_TRACE(msg);
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  EXPECT_EQ(msg.rfind("step 42, time 0.125: ", 0), 0u);
  const std::string names = "particle ID " + std::to_string(id) + ": " + field + " = ";
  EXPECT_NE(msg.find(names), std::string::npos);
}

}  // namespace

TEST(StateCheck, SoundStatePasses) {
  const Particles p = sound_state();
  EXPECT_EQ(message_of(p, every(p)), "");
}

TEST(StateCheck, EveryDoubleFieldHasItsOwnName) {
  const Particles p = sound_state();
  const auto names = particle_field_names(p);
  EXPECT_NE(std::find(names.begin(), names.end(), "pos.x"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "h"), names.end());
  const std::set<std::string> distinct(names.begin(), names.end());
  EXPECT_EQ(distinct.size(), names.size());
  for (const auto& name : names) EXPECT_EQ(name.find("field #"), std::string::npos) << name;
}

TEST(StateCheck, NanOrInfInEachDoubleFieldIsNamed) {
  const Particles sound = sound_state();
  const auto names = particle_field_names(sound);
  for (const double bad : {kNan, kInf, -kInf}) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      Particles p = sound;
      std::size_t seen = 0;
      p.for_each_field([&](auto& field) {
        if constexpr (std::is_same_v<typename std::decay_t<decltype(field)>::value_type, double>)
          if (seen++ == k) field[5] = bad;
      });
      const std::string msg = message_of(p, every(p));
      expect_names(msg, 105, names[k]);
      EXPECT_NE(msg.find("must be finite"), std::string::npos) << msg;
    }
  }
}

TEST(StateCheck, NonPositiveHMassEntropyEnergyAreNamed) {
  const Particles sound = sound_state();
  const std::pair<std::vector<double> Particles::*, const char*> cases[] = {
      {&Particles::h, "h"},
      {&Particles::mass, "mass"},
      {&Particles::entropy, "entropy"},
      {&Particles::internal_energy, "internal_energy"},
      {&Particles::thermal_pred, "thermal_pred"}};
  for (const auto& [member, name] : cases)
    for (const double bad : {0.0, -0.0, -1e-300, -3.0}) {
      Particles p = sound;
      (p.*member)[2] = bad;
      const std::string msg = message_of(p, every(p));
      expect_names(msg, 102, name);
      EXPECT_NE(msg.find("must be > 0"), std::string::npos) << msg;
    }
}

TEST(StateCheck, OnlyTheGivenParticlesAreChecked) {
  Particles p = sound_state();
  p.h[3] = -1.0;
  p.pos[1][6] = kNan;
  EXPECT_EQ(message_of(p, {0, 1, 2, 4, 5, 7}), "");
  expect_names(message_of(p, {7, 6, 3}), 106, "pos.y");
}

TEST(StateCheck, FirstBadParticleInIndexOrderIsReported) {
  Particles p = sound_state();
  p.mass[6] = 0.0;
  p.vsig_max[4] = kInf;
  expect_names(message_of(p, every(p)), 104, "vsig_max");
  expect_names(message_of(p, {7, 6, 5, 4}), 106, "mass");
}

TEST(StateCheck, NonFiniteIsReportedBeforeSignWithinAParticle) {
  Particles p = sound_state();
  p.h[1] = -1.0;
  p.curl_v[1] = kNan;  // later in for_each_field order than h, but non-finite comes first
  const std::string msg = message_of(p, every(p));
  expect_names(msg, 101, "curl_v");
}
