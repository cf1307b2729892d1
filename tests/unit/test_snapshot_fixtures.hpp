#pragma once
// Shared set-up of the snapshot tests: a temporary directory per test, particles with every field
// random, a SnapshotInfo, and raw HDF5 access that does not go through the code under test.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/io/initial_conditions.hpp"
#include "psph/io/snapshot_info.hpp"

namespace psph::test {

namespace fs = std::filesystem;

class SnapshotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("psph_" + std::string(info->test_suite_name()) + "_" + std::to_string(::getpid()) + "_" +
            info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Every field filled with distinct random values, so that a swapped or truncated field shows.
inline Particles random_particles(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Particles p;
  hold_optional_fields(p, OptionalFields::all());
  p.resize(n);
  p.for_each_field([&](auto& field) {
    for (auto& x : field) x = static_cast<std::decay_t<decltype(x)>>(uniform(rng) * 1e6);
  });
  for (std::size_t i = 0; i < n; ++i) p.id[i] = 1000 + 7 * i;  // unique
  for (auto& m : p.mass) m += 1.0;                             // positive
  return p;
}

inline SnapshotInfo test_info() {
  SnapshotInfo info;
  info.time = 0.0204541;
  info.box = Box{{6.0, 6.0, 6.0}, true};
  info.units = default_units();
  info.gamma = 5.0 / 3.0;
  info.formulation = "pressure-entropy";
  info.kernel = "cubic-spline";
  info.num_ngb = 32.0;
  info.parameters = {{"SphFormulation", "pressure-entropy"}, {"DesNumNgb", "32"},
                     {"BoxSize", "6.0"}};
  return info;
}

// --- raw HDF5 access, independent of the code under test ---

struct Opened {
  hid_t file;
  explicit Opened(const fs::path& p) : file(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~Opened() { H5Fclose(file); }
};

struct AttrInfo {
  H5T_class_t type_class;
  std::size_t type_size;
  int rank;
  hssize_t points;
  bool variable_string;
  H5T_str_t pad;
  H5T_sign_t sign;  // integers only
};

inline AttrInfo attr_info(hid_t file, const char* object, const char* name) {
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << " " << name;
  const hid_t t = H5Aget_type(a), s = H5Aget_space(a);
  AttrInfo info{H5Tget_class(t), H5Tget_size(t), H5Sget_simple_extent_ndims(s),
                H5Sget_simple_extent_npoints(s), H5Tis_variable_str(t) > 0, H5T_STR_ERROR,
                H5T_SGN_ERROR};
  if (info.type_class == H5T_STRING) info.pad = H5Tget_strpad(t);
  if (info.type_class == H5T_INTEGER) info.sign = H5Tget_sign(t);
  H5Sclose(s);
  H5Tclose(t);
  H5Aclose(a);
  return info;
}

inline std::vector<double> attr_doubles(hid_t file, const char* object, const char* name) {
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t s = H5Aget_space(a);
  std::vector<double> v(H5Sget_simple_extent_npoints(s));
  H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
  H5Sclose(s);
  H5Aclose(a);
  return v;
}

inline std::string attr_string(hid_t file, const char* object, const char* name) {
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  std::string s(H5Tget_size(t), '\0');
  H5Aread(a, t, s.data());
  H5Tclose(t);
  H5Aclose(a);
  return s.substr(0, s.find('\0'));
}

// Names of the attributes of an object, and of the members of a group, in HDF5's name order.
inline std::vector<std::string> attr_names(hid_t file, const char* object) {
  std::vector<std::string> names;
  const auto add = [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  H5Aiterate_by_name(file, object, H5_INDEX_NAME, H5_ITER_INC, nullptr, add, &names, H5P_DEFAULT);
  return names;
}

inline std::vector<std::string> member_names(hid_t file, const char* group) {
  std::vector<std::string> names;
  const auto add = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  H5Literate_by_name(file, group, H5_INDEX_NAME, H5_ITER_INC, nullptr, add, &names, H5P_DEFAULT);
  return names;
}

inline bool has_link(hid_t file, const char* path) { return H5Lexists(file, path, H5P_DEFAULT) > 0; }

inline std::vector<double> dataset_doubles(hid_t file, const std::string& path) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  std::vector<double> v(H5Sget_simple_extent_npoints(s));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  return v;
}

inline bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

// A snapshot read back as initial conditions carries every written field bit for bit, u as the
// thermal variable (Flag_Entropy_ICs = 0), and the box and time of the header.
inline void expect_ic_round_trip(const InitialConditions& ic, const Particles& p,
                                 const SnapshotInfo& info) {
  EXPECT_EQ(ic.particles.id, p.id);
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(bitwise_equal(ic.particles.pos[c], p.pos[c]));
    EXPECT_TRUE(bitwise_equal(ic.particles.vel[c], p.vel[c]));
  }
  EXPECT_TRUE(bitwise_equal(ic.particles.mass, p.mass));
  EXPECT_TRUE(bitwise_equal(ic.particles.h, p.h));
  EXPECT_TRUE(bitwise_equal(ic.particles.internal_energy, p.internal_energy));
  EXPECT_EQ(ic.thermal, ThermalVariable::energy);
  ASSERT_TRUE(ic.box_size && ic.time);
  EXPECT_EQ(*ic.box_size, info.box.size);
  EXPECT_EQ(*ic.time, info.time);
}

}  // namespace psph::test
