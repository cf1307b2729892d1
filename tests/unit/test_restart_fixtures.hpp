#pragma once
// Shared set-up of the restart tests: a temporary directory per test, a state whose every value
// is a distinct random bit pattern (so a swapped, shifted or converted field shows), and raw
// HDF5 edits that do not go through the code under test.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "psph/app/particle_totals.hpp"
#include "psph/app/restart_file.hpp"
#include "psph/app/restart_keys.hpp"
#include "psph/core/error.hpp"

namespace psph::test {

namespace fs = std::filesystem;

class RestartTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("psph_" + std::string(info->test_suite_name()) + "_" +
                                        std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Every field (of those `fields` adds, all by default) random bits (NaN payloads, infinities,
// subnormals, -0 included) except mass, which is a positive number so that totals are
// meaningful; IDs unique.
inline Particles random_state(std::size_t n, std::uint64_t seed,
                              OptionalFields fields = OptionalFields::all()) {
  std::mt19937_64 rng(seed);
  Particles p;
  hold_optional_fields(p, fields);
  p.resize(n);
  p.for_each_field([&](auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    for (auto& x : field) x = std::bit_cast<T>(static_cast<std::uint64_t>(rng()));
  });
  std::uniform_real_distribution<double> uniform(1.0, 2.0);
  for (std::size_t i = 0; i < n; ++i) p.id[i] = 1000 + 7 * i + seed;
  for (auto& m : p.mass) m = uniform(rng) / static_cast<double>(n);
  if (n > 3) p.pos[0][0] = -0.0, p.vel[1][1] = 4.9e-324, p.h[2] = -1.0 / 0.0, p.alpha[3] = 1e308;
  return p;
}

// Steps anywhere on the timeline: bin b, begin <= end <= 2^max_bin.
inline ParticleSteps random_steps(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  ParticleSteps s;
  s.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.bin[i] = static_cast<int>(rng() % (Timeline::max_bin + 1));
    s.begin[i] = static_cast<Tick>(rng() % Timeline::ticks);
    s.end[i] = s.begin[i] + static_cast<Tick>(rng() % (Timeline::ticks - s.begin[i] + 1));
  }
  return s;
}

inline RestartHeader sample_header(const Particles& all, int num_ranks, int rank,
                                   std::size_t in_file) {
  RestartHeader h;
  h.code_version = "test";
  h.num_ranks = num_ranks;
  h.rank = rank;
  const ParticleTotals totals = particle_totals(all);
  h.total_particles = totals.count;
  h.total_mass = totals.mass;
  h.particles_in_file = in_file;
  h.physics_keys = "SphFormulation pressure-entropy\nGammaAdiabatic 1.6666666666666667\n";
  h.physics_checksum = keys_checksum(h.physics_keys);
  h.fields = all.optional;
  return h;
}

inline RestartRun sample_run(const Particles& all) {
  RestartRun r;
  r.time = 0.0123456789012345678;
  r.step = 12345678901;
  r.snapshot_number = 7;
  r.next_snapshot_time = 0.02;
  r.particle_updates = 98765432109876;
  r.segment_begin = 0.01;
  r.segment_end = 0.0204541;
  r.now = Timeline::ticks - 3;
  r.pm_begin = Timeline::ticks - 4;  // inside a PM step of 4 ticks
  r.pm_end = Timeline::ticks;
  r.box = Box{{6.0, 5.5, 0.1}, true};
  r.start = particle_totals(all);
  return r;
}

// Rows [begin, begin + n) of every field of p.
inline Particles slice(Particles p, std::size_t begin, std::size_t n) {
  p.for_each_field([&](auto& field) {
    field.erase(field.begin() + static_cast<std::ptrdiff_t>(begin + n), field.end());
    field.erase(field.begin(), field.begin() + static_cast<std::ptrdiff_t>(begin));
  });
  return p;
}

// The bytes of every field of p, in for_each_field() order.
inline std::vector<std::string> field_bytes(const Particles& p) {
  std::vector<std::string> out;
  p.for_each_field([&](const auto& field) {
    out.emplace_back(reinterpret_cast<const char*>(field.data()), field.size() * sizeof(field[0]));
  });
  return out;
}

// got holds the fields of want, each with the same bits.
inline void expect_same_state(const Particles& got, const Particles& want) {
  EXPECT_EQ(to_text(got.optional), to_text(want.optional));
  const auto a = field_bytes(got), b = field_bytes(want);
  ASSERT_EQ(a.size(), b.size());
  const std::vector<const char*> names = held_field_names(want);
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_TRUE(a[k] == b[k]) << names[k] << " differs";
}

// The message of the InputError f() throws ("" if it does not throw one).
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Raw HDF5 edits of a written file: replace an attribute of a group by a 32-bit integer or a
// string, or a dataset by a shorter one; whether a link exists.
inline void set_int_attribute(const fs::path& file, const char* group, const char* name, int v) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, group, H5P_DEFAULT);
  H5Adelete(g, name);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(g, name, H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_INT, &v);
  H5Aclose(a), H5Sclose(space), H5Gclose(g), H5Fclose(f);
}

inline void set_string_attribute(const fs::path& file, const char* group, const char* name,
                                 const std::string& v) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, group, H5P_DEFAULT);
  H5Adelete(g, name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, v.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(g, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, v.c_str());
  H5Aclose(a), H5Sclose(space), H5Tclose(type), H5Gclose(g), H5Fclose(f);
}

inline bool has_link(const fs::path& file, const char* path) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const bool found = H5Lexists(f, path, H5P_DEFAULT) > 0;
  H5Fclose(f);
  return found;
}

inline void replace_with_short_dataset(const fs::path& file, const char* path, hsize_t rows) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, path, H5P_DEFAULT);
  const hid_t space = H5Screate_simple(1, &rows, nullptr);
  const hid_t d = H5Dcreate2(f, path, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::vector<double> zeros(rows, 1.0);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data());
  H5Dclose(d), H5Sclose(space), H5Fclose(f);
}

}  // namespace psph::test
