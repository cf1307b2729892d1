// Snapshot writer: layout and types that yt / pynbody need (docs/snapshot-readers.md),
// bitwise round trip through the IC reader, unit metadata, and atomic replacement on failure.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "psph/core/constants.hpp"
#include "psph/core/error.hpp"
#include "psph/io/initial_conditions.hpp"
#include "psph/io/row_range.hpp"
#include "psph/io/snapshot_files.hpp"
#include "psph/io/snapshot_groups.hpp"
#include "psph/io/snapshot_writer.hpp"
#include "test_snapshot_fixtures.hpp"

namespace fs = std::filesystem;
using namespace psph;
using namespace psph::test;

namespace {

using SnapshotIo = SnapshotTest;

// pynbody's reading of a VarDescription (gadgethdf.py, _get_units_from_description): a unit name
// found in the text has power 1, or the number after '^' (pynbody drops the last character of the
// string and takes the first word), negated when the name follows '/'.
double pynbody_power(const std::string& d, const std::string& unit) {
  const auto s = d.find(unit);
  if (s == std::string::npos) return 0.0;
  double power = (s > 0 && d[s - 1] == '/') ? -1.0 : 1.0;
  const auto after = s + unit.size();
  if (after < d.size() && d[after] == '^') {
    std::string rest = d.substr(after + 1, d.size() - 1 - (after + 1));
    const bool negative = rest[0] == '-';
    if (negative) rest = rest.substr(1);
    power *= (negative ? -1.0 : 1.0) * std::stod(rest.substr(0, rest.find(' ')));
  }
  return power;
}

}  // namespace

TEST_F(SnapshotIo, RoundTripThroughIcReaderIsBitwise) {
  const Particles p = random_particles(50, 1);
  const SnapshotInfo info = test_info();
  write_snapshot(dir_ / "snap.hdf5", p, info);
  const InitialConditions ic = read_initial_conditions((dir_ / "snap.hdf5").string());
  expect_ic_round_trip(ic, p, info);
  EXPECT_TRUE(ic.has_smoothing_length);
}

TEST_F(SnapshotIo, DerivedFieldsAreStoredBitwise) {
  const Particles p = random_particles(20, 2);
  write_snapshot(dir_ / "snap.hdf5", p, test_info());
  const Opened f(dir_ / "snap.hdf5");
  EXPECT_TRUE(bitwise_equal(dataset_doubles(f.file, "/PartType0/Density"), p.density));
  EXPECT_TRUE(bitwise_equal(dataset_doubles(f.file, "/PartType0/Pressure"), p.pressure));
  EXPECT_TRUE(bitwise_equal(dataset_doubles(f.file, "/PartType0/Entropy"), p.entropy));
  EXPECT_TRUE(bitwise_equal(dataset_doubles(f.file, "/PartType0/NumberOfNeighbours"), p.num_ngb));
  EXPECT_TRUE(bitwise_equal(dataset_doubles(f.file, "/PartType0/Alpha"), p.alpha));
  EXPECT_FALSE(has_link(f.file, "/PartType0/Acceleration"));
  EXPECT_FALSE(has_link(f.file, "/PartType0/RateOfChangeOfEntropy"));
}

TEST_F(SnapshotIo, HeaderHasGadgetTypes) {
  write_snapshot(dir_ / "snap.hdf5", random_particles(10, 3), test_info());
  const Opened f(dir_ / "snap.hdf5");
  const auto is = [&](const char* name, H5T_class_t cls, std::size_t size, hssize_t points) {
    const AttrInfo a = attr_info(f.file, "/Header", name);
    EXPECT_EQ(a.type_class, cls) << name;
    EXPECT_EQ(a.type_size, size) << name;
    EXPECT_EQ(a.points, points) << name;
  };
  is("NumPart_ThisFile", H5T_INTEGER, 4, 6);
  is("NumPart_Total", H5T_INTEGER, 4, 6);
  is("NumPart_Total_HighWord", H5T_INTEGER, 4, 6);
  is("MassTable", H5T_FLOAT, 8, 6);
  for (const char* scalar : {"Time", "Redshift", "BoxSize", "Omega0", "OmegaLambda", "HubbleParam"}) {
    is(scalar, H5T_FLOAT, 8, 1);
    EXPECT_EQ(attr_info(f.file, "/Header", scalar).rank, 0) << scalar;  // scalar, not [1]
  }
  is("NumFilesPerSnapshot", H5T_INTEGER, 4, 1);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "NumPart_ThisFile")[0], 10.0);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "MassTable"), std::vector<double>(6, 0.0));
  EXPECT_EQ(attr_doubles(f.file, "/Header", "OmegaLambda")[0], 0.0);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "HubbleParam")[0], 1.0);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "Flag_DoublePrecision")[0], 1.0);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "Flag_Entropy_ICs")[0], 0.0);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "NumFilesPerSnapshot")[0], 1.0);
  // Time_GYR = t * (kpc / (km/s)) / Gyr; kpc/(km/s) = 0.9778 Gyr. Tolerance: roundoff only.
  const double gyr = 0.0204541 * constants::kiloparsec_cm / constants::km_cm / (1e9 * constants::year_s);
  EXPECT_NEAR(attr_doubles(f.file, "/Header", "Time_GYR")[0], gyr, 1e-15);
  EXPECT_NEAR(gyr, 0.02, 1e-4);  // the parameter file's "20 Myr"
  EXPECT_FALSE(has_link(f.file, "/Config") || has_link(f.file, "/Constants"));  // yt misdetection
  EXPECT_LT(H5Aexists_by_name(f.file, "/Header", "Code", H5P_DEFAULT), 1);
}

TEST_F(SnapshotIo, BoxSizeIsScalarForCubeAndVectorOtherwise) {
  SnapshotInfo info = test_info();
  write_snapshot(dir_ / "cube.hdf5", random_particles(4, 4), info);
  info.box = Box{{1.0, 2.0, 0.5}, true};
  write_snapshot(dir_ / "slab.hdf5", random_particles(4, 4), info);
  const Opened cube(dir_ / "cube.hdf5"), slab(dir_ / "slab.hdf5");
  EXPECT_EQ(attr_info(cube.file, "/Header", "BoxSize").rank, 0);
  EXPECT_EQ(attr_doubles(slab.file, "/Header", "BoxSize"), (std::vector<double>{1.0, 2.0, 0.5}));
  const auto ic = read_initial_conditions((dir_ / "slab").string());
  ASSERT_TRUE(ic.box_size);
  EXPECT_EQ(*ic.box_size, info.box.size);
}

TEST_F(SnapshotIo, UnitsGroupMatchesUnits) {
  write_snapshot(dir_ / "snap.hdf5", random_particles(3, 5), test_info());
  const Opened f(dir_ / "snap.hdf5");
  const Units u = default_units();
  const auto unit = [&](const char* name) { return attr_doubles(f.file, "/Units", name)[0]; };
  EXPECT_EQ(unit("UnitLength_in_cm"), constants::kiloparsec_cm);
  EXPECT_EQ(unit("UnitMass_in_g"), 1e10 * constants::solar_mass_g);
  EXPECT_EQ(unit("UnitVelocity_in_cm_per_s"), 1e5);
  // Derived units, up to roundoff (2 operations): t = L / V, E = M V^2.
  EXPECT_NEAR(unit("UnitTime_in_s") / (u.length_cm / 1e5), 1.0, 1e-15);
  EXPECT_NEAR(unit("UnitEnergy_in_cgs") / (u.mass_g * 1e10), 1.0, 1e-15);
}

TEST_F(SnapshotIo, StringAttributesAreFixedLengthAscii) {
  write_snapshot(dir_ / "snap.hdf5", random_particles(3, 6), test_info());
  const Opened f(dir_ / "snap.hdf5");
  for (const auto& [object, name] : std::vector<std::pair<const char*, const char*>>{
           {"/Parameters", "SphFormulation"}, {"/HydroScheme", "Kernel function"},
           {"/HydroScheme", "Smoothing length"}, {"/PartType0/Density", "VarDescription"}}) {
    const AttrInfo a = attr_info(f.file, object, name);
    EXPECT_EQ(a.type_class, H5T_STRING) << object << " " << name;
    EXPECT_FALSE(a.variable_string) << object << " " << name;
    EXPECT_EQ(a.pad, H5T_STR_NULLTERM) << object << " " << name;
  }
  EXPECT_EQ(attr_string(f.file, "/Parameters", "DesNumNgb"), "32");
  EXPECT_EQ(attr_string(f.file, "/HydroScheme", "Scheme"), "pressure-entropy");
  EXPECT_EQ(attr_string(f.file, "/HydroScheme", "Kernel function"), "cubic-spline");
  EXPECT_EQ(attr_doubles(f.file, "/HydroScheme", "Kernel target N_ngb")[0], 32.0);
  EXPECT_EQ(attr_doubles(f.file, "/HydroScheme", "Adiabatic index")[0], 5.0 / 3.0);
  EXPECT_NE(attr_string(f.file, "/HydroScheme", "Smoothing length").find("support radius"),
            std::string::npos);
}

// yt merges /Parameters over /Header, so a parameter named like a Header attribute must not
// replace it; pynbody reads BoxSize and Time_GYR from a non-empty /Parameters.
TEST_F(SnapshotIo, ParametersNeverShadowHeaderAttributes) {
  write_snapshot(dir_ / "snap.hdf5", random_particles(3, 7), test_info());
  const Opened f(dir_ / "snap.hdf5");
  EXPECT_EQ(attr_string(f.file, "/Parameters", "psph:BoxSize"), "6.0");
  EXPECT_EQ(attr_info(f.file, "/Parameters", "BoxSize").type_class, H5T_FLOAT);
  EXPECT_EQ(attr_doubles(f.file, "/Parameters", "BoxSize"), attr_doubles(f.file, "/Header", "BoxSize"));
  EXPECT_EQ(attr_doubles(f.file, "/Parameters", "Time_GYR"),
            attr_doubles(f.file, "/Header", "Time_GYR"));
  EXPECT_EQ(stored_parameter_name("KernelType"), "KernelType");
  EXPECT_EQ(stored_parameter_name("Time"), "psph:Time");
}

// Dimensions known independently of the code (docs/snapshot-readers.md, SWIFT; A = P / rho^gamma).
TEST_F(SnapshotIo, EveryDatasetCarriesConsistentUnits) {
  struct Expect { const char* name; double m, l, t; };
  const double g = 1.4;  // a non-default gamma, so that A's powers are not the 5/3 ones
  const std::vector<Expect> expected{
      {"Coordinates", 0, 1, 0}, {"Velocities", 0, 1, -1}, {"ParticleIDs", 0, 0, 0},
      {"Masses", 1, 0, 0}, {"InternalEnergy", 0, 2, -2}, {"Density", 1, -3, 0},
      {"SmoothingLength", 0, 1, 0}, {"Pressure", 1, -1, -2}, {"Entropy", 1 - g, 3 * g - 1, -2},
      {"NumberOfNeighbours", 0, 0, 0}, {"Alpha", 0, 0, 0}, {"Acceleration", 0, 1, -2},
      {"RateOfChangeOfEntropy", 1 - g, 3 * g - 1, -3}};
  SnapshotInfo info = test_info();
  info.gamma = g;
  info.write_acceleration = info.write_thermal_rate = true;
  write_snapshot(dir_ / "snap.hdf5", random_particles(3, 8), info);
  const Opened f(dir_ / "snap.hdf5");
  const Units u = info.units;
  for (const Expect& e : expected) {
    const std::string path = std::string("/PartType0/") + e.name;
    ASSERT_TRUE(has_link(f.file, path.c_str())) << path;
    const double factor = attr_doubles(f.file, path.c_str(), "CGSConversionFactor")[0];
    const double exact =
        std::pow(u.mass_g, e.m) * std::pow(u.length_cm, e.l) * std::pow(u.time_s(), e.t);
    EXPECT_NEAR(factor / exact, 1.0, 1e-13) << path;  // pow roundoff on factors up to 1e43
    const std::string d = attr_string(f.file, path.c_str(), "VarDescription");
    EXPECT_NEAR(pynbody_power(d, "U_M"), e.m, 1e-14) << d;  // exponents printed exactly
    EXPECT_NEAR(pynbody_power(d, "U_L"), e.l, 1e-14) << d;
    EXPECT_NEAR(pynbody_power(d, "U_T"), e.t, 1e-14) << d;
    for (const char* unit : {"U_M", "U_L", "U_T"}) EXPECT_EQ(d.find(unit), d.rfind(unit)) << d;
    for (const char* foreign : {"U_V", "[K]", "SOLAR_MASS", "SEC_PER_YEAR"})
      EXPECT_EQ(d.find(foreign), std::string::npos) << d;
    EXPECT_EQ(attr_doubles(f.file, path.c_str(), "aexp-scale-exponent")[0], 0.0);
    EXPECT_EQ(attr_doubles(f.file, path.c_str(), "h-scale-exponent")[0], 0.0);
  }
}

TEST_F(SnapshotIo, OptionalRatesFollowTheEvolvedVariable) {
  Particles p = random_particles(5, 9);
  SnapshotInfo info = test_info();
  info.write_acceleration = info.write_thermal_rate = true;
  info.evolved = ThermalVariable::energy;
  write_snapshot(dir_ / "snap.hdf5", p, info);
  const Opened f(dir_ / "snap.hdf5");
  EXPECT_TRUE(bitwise_equal(dataset_doubles(f.file, "/PartType0/RateOfChangeOfInternalEnergy"),
                            p.dthermal_dt));
  EXPECT_FALSE(has_link(f.file, "/PartType0/RateOfChangeOfEntropy"));
  const std::vector<double> acc = dataset_doubles(f.file, "/PartType0/Acceleration");
  ASSERT_EQ(acc.size(), 15u);
  for (std::size_t i = 0; i < 5; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(acc[3 * i + c], p.acc[c][i]);  // (N, 3) row-major
  EXPECT_EQ(attr_string(f.file, "/HydroScheme", "Evolved thermal variable"), "InternalEnergy");
}

TEST_F(SnapshotIo, FaultAtAnyStepLeavesNoFile) {
  const Particles p = random_particles(8, 10);
  std::vector<std::string> objects;
  write_snapshot(dir_ / "probe.hdf5", p, test_info(),
                 [&](const std::string& o) { objects.push_back(o); });
  ASSERT_GE(objects.size(), 15u);  // 4 groups + 11 gas datasets + PartType0
  for (const std::string& victim : objects) {
    const fs::path target = dir_ / "snap.hdf5";
    const auto fault = [&](const std::string& o) {
      if (o == victim) throw std::runtime_error("injected fault at " + o);
    };
    EXPECT_THROW(write_snapshot(target, p, test_info(), fault), std::runtime_error) << victim;
    EXPECT_FALSE(fs::exists(target)) << victim;
    EXPECT_FALSE(fs::exists(temporary_file_name(dir_ / "snap.hdf5", getpid()))) << victim;
  }
}

TEST_F(SnapshotIo, FailedRewriteKeepsThePreviousCompleteFile) {
  const Particles first = random_particles(6, 11), second = random_particles(9, 12);
  const fs::path target = dir_ / "snap.hdf5";
  write_snapshot(target, first, test_info());
  const auto fault = [](const std::string& o) {
    if (o == "/PartType0/Density") throw std::runtime_error("disk full");
  };
  EXPECT_THROW(write_snapshot(target, second, test_info(), fault), std::runtime_error);
  EXPECT_EQ(read_initial_conditions(target.string()).particles.id, first.id);
  EXPECT_FALSE(fs::exists(temporary_file_name(dir_ / "snap.hdf5", getpid())));
}

TEST_F(SnapshotIo, UnwritableDestinationsFailWithOneLineMessage) {
  const Particles p = random_particles(4, 13);
  const fs::path missing_dir = dir_ / "no_such_dir" / "snap.hdf5";
  try {
    write_snapshot(missing_dir, p, test_info());
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(temporary_file_name(missing_dir, getpid()).string() + ": cannot create file"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  // A directory in the way: the rename of the finished file fails, and the temporary goes.
  fs::create_directories(dir_ / "busy.hdf5" / "inside");
  EXPECT_THROW(write_snapshot(dir_ / "busy.hdf5", p, test_info()), RunError);
  EXPECT_FALSE(fs::exists(temporary_file_name(dir_ / "busy.hdf5", getpid())));
  EXPECT_TRUE(fs::is_directory(dir_ / "busy.hdf5"));
}

// A killed run leaves "<name>.<pid>.tmp"; the next write of <name> (say, by the restarted run,
// another process) removes it, and nothing else.
TEST_F(SnapshotIo, NextWriteOfASnapshotRemovesTheTemporaryOfAKilledOne) {
  const std::vector<fs::path> left = {dir_ / "snap.hdf5.12345.tmp", dir_ / "snap.hdf5.x1.tmp",
                                      dir_ / "snap.hdf5.tmp", dir_ / "other.hdf5.12345.tmp"};
  for (const fs::path& path : left) std::ofstream(path) << "partial";
  write_snapshot(dir_ / "snap.hdf5", random_particles(4, 15), test_info());
  EXPECT_FALSE(fs::exists(left[0]));
  for (std::size_t k = 1; k < left.size(); ++k) EXPECT_TRUE(fs::exists(left[k])) << left[k];
}

TEST_F(SnapshotIo, InconsistentParticleFieldsAreRefused) {
  Particles p = random_particles(5, 14);
  p.h.pop_back();
  try {
    write_snapshot(dir_ / "snap.hdf5", p, test_info());
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("/PartType0/SmoothingLength: particle field has 4 entries "
                                         "for 5 particles"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "snap.hdf5"));
  EXPECT_FALSE(fs::exists(temporary_file_name(dir_ / "snap.hdf5", getpid())));
}

TEST_F(SnapshotIo, EmptyParticleSetRoundTrips) {
  write_snapshot(dir_ / "empty.hdf5", Particles{}, test_info());
  EXPECT_EQ(read_initial_conditions((dir_ / "empty").string()).particles.size(), 0u);
}

TEST_F(SnapshotIo, NothingIsPrintedOnFailure) {
  ::testing::internal::CaptureStderr();
  EXPECT_THROW(write_snapshot(dir_ / "none" / "x.hdf5", Particles{}, test_info()), RunError);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

// The order guarantee (docs/snapshot-format.md): rows in ascending ParticleIDs order whatever the
// order in memory, each row holding its own particle's values (checked by lookup, not by sorting
// with the code's own sort).
TEST_F(SnapshotIo, RowsAreInParticleIdOrder) {
  Particles p = random_particles(200, 15);
  std::mt19937_64 rng(16);
  std::shuffle(p.id.begin(), p.id.end(), rng);  // unique IDs in random order
  write_snapshot(dir_ / "snap.hdf5", p, test_info());
  std::map<double, std::size_t> index_of_id;  // IDs < 2^53: exact as doubles
  for (std::size_t i = 0; i < p.size(); ++i) index_of_id[static_cast<double>(p.id[i])] = i;
  const Opened f(dir_ / "snap.hdf5");
  const std::vector<double> ids = dataset_doubles(f.file, "/PartType0/ParticleIDs");
  const std::vector<double> pos = dataset_doubles(f.file, "/PartType0/Coordinates");
  const std::vector<double> u = dataset_doubles(f.file, "/PartType0/InternalEnergy");
  ASSERT_EQ(ids.size(), p.size());
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::size_t i = index_of_id.at(ids[k]);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(pos[3 * k + c], p.pos[c][i]);  // copied: exact
    EXPECT_EQ(u[k], p.internal_energy[i]);
  }
}

// GADGET's multi-file names, and the even split of the rows among files (and ranks).
TEST(SnapshotFiles, NamesAndSharesFollowGadget) {
  EXPECT_EQ(snapshot_file_name("out/snapshot_003.hdf5", 0, 1), fs::path("out/snapshot_003.hdf5"));
  EXPECT_EQ(snapshot_file_name("out/snapshot_003.hdf5", 2, 4), fs::path("out/snapshot_003.2.hdf5"));
  // Brute force over small cases: contiguous, in order, covering, sizes within one row.
  for (std::uint64_t total = 0; total < 40; ++total)
    for (int parts = 1; parts < 9; ++parts) {
      std::uint64_t next = 0;
      for (int k = 0; k < parts; ++k) {
        const RowRange r = even_share(total, k, parts);
        EXPECT_EQ(r.first, next);
        EXPECT_LE(r.count, total / parts + 1);
        EXPECT_GE(r.count, total / parts);
        next += r.count;
      }
      EXPECT_EQ(next, total);
    }
  // No overflow of N k for N near 2^64: the last share ends at N exactly.
  const std::uint64_t huge = ~std::uint64_t{0} - 5;
  const RowRange last = even_share(huge, 6, 7);
  EXPECT_EQ(last.first + last.count, huge);
  EXPECT_EQ(last.first, huge / 7 * 6 + huge % 7 * 6 / 7);
  const RowRange both = overlap({10, 5}, {12, 10}), none = overlap({0, 3}, {3, 3});
  EXPECT_EQ(both.first, 12u);
  EXPECT_EQ(both.count, 3u);
  EXPECT_EQ(none.count, 0u);
}
