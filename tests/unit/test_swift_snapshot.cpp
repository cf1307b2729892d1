// SnapshotFormat swift: the structure and types that yt (swift frontend), pynbody (SwiftSnap) and
// swiftsimio need (docs/snapshot-readers.md: both layouts, SWIFT layout), the same data as
// the GADGET layout, a bitwise round trip through the IC reader, and the atomic write.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "psph/core/constants.hpp"
#include "psph/io/initial_conditions.hpp"
#include "psph/io/snapshot_format.hpp"
#include "psph/io/snapshot_files.hpp"
#include "psph/io/snapshot_writer.hpp"
#include "psph/params/registry.hpp"
#include "test_snapshot_fixtures.hpp"

using namespace psph;
using namespace psph::test;

namespace {

using SwiftSnapshot = SnapshotTest;

SnapshotInfo swift_info() {
  SnapshotInfo info = test_info();
  info.format = SnapshotFormat::swift;
  return info;
}

void expect_type(hid_t file, const char* object, const char* name, H5T_class_t cls,
                 std::size_t size, int rank, hssize_t points) {
  const AttrInfo a = attr_info(file, object, name);
  EXPECT_EQ(a.type_class, cls) << object << " " << name;
  EXPECT_EQ(a.type_size, size) << object << " " << name;
  EXPECT_EQ(a.rank, rank) << object << " " << name;
  EXPECT_EQ(a.points, points) << object << " " << name;
}

// A fixed-length, NUL-terminated string (yt calls .decode(); variable-length strings break it).
void expect_fixed_string(hid_t file, const char* object, const char* name) {
  const AttrInfo a = attr_info(file, object, name);
  EXPECT_EQ(a.type_class, H5T_STRING) << object << " " << name;
  EXPECT_FALSE(a.variable_string) << object << " " << name;
  EXPECT_EQ(a.pad, H5T_STR_NULLTERM) << object << " " << name;
}

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST_F(SwiftSnapshot, HeaderHasSwiftTypes) {
  write_snapshot(dir_ / "snap.hdf5", random_particles(10, 1), swift_info());
  const Opened f(dir_ / "snap.hdf5");
  expect_fixed_string(f.file, "/Header", "Code");
  EXPECT_EQ(attr_string(f.file, "/Header", "Code"), "SWIFT");  // selects yt's swift frontend
  EXPECT_EQ(attr_string(f.file, "/Header", "OutputType"), "FullVolume");
  expect_type(f.file, "/Header", "BoxSize", H5T_FLOAT, 8, 1, 3);  // a 3-vector even for a cube
  expect_type(f.file, "/Header", "Dimension", H5T_INTEGER, 4, 1, 1);
  for (const char* one : {"Time", "Redshift", "Scale-factor"})
    expect_type(f.file, "/Header", one, H5T_FLOAT, 8, 1, 1);  // [1], which swiftsimio indexes
  expect_type(f.file, "/Header", "NumPart_ThisFile", H5T_INTEGER, 8, 1, 7);
  for (const char* count : {"NumPart_Total", "NumPart_Total_HighWord", "Flag_Entropy_ICs"}) {
    expect_type(f.file, "/Header", count, H5T_INTEGER, 4, 1, 7);
    EXPECT_EQ(attr_info(f.file, "/Header", count).sign, H5T_SGN_NONE) << count;
  }
  expect_type(f.file, "/Header", "CanHaveTypes", H5T_INTEGER, 4, 1, 7);
  expect_type(f.file, "/Header", "MassTable", H5T_FLOAT, 8, 1, 7);
  expect_type(f.file, "/Header", "NumFilesPerSnapshot", H5T_INTEGER, 4, 1, 1);
  const std::vector<double> gas_only{10, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(attr_doubles(f.file, "/Header", "NumPart_ThisFile"), gas_only);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "NumPart_Total"), gas_only);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "CanHaveTypes"),
            (std::vector<double>{1, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(attr_doubles(f.file, "/Header", "MassTable"), std::vector<double>(7, 0.0));
  EXPECT_EQ(attr_doubles(f.file, "/Header", "Dimension")[0], 3.0);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "Time")[0], 0.0204541);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "Scale-factor")[0], 1.0);
  EXPECT_EQ(attr_doubles(f.file, "/Header", "BoxSize"), (std::vector<double>{6.0, 6.0, 6.0}));
}

// swiftsimio raises KeyError on any other attribute in Units and IndexError on scalars.
TEST_F(SwiftSnapshot, UnitsGroupsHoldExactlyTheFiveSwiftUnits) {
  write_snapshot(dir_ / "snap.hdf5", random_particles(3, 2), swift_info());
  const Opened f(dir_ / "snap.hdf5");
  const Units u = default_units();
  for (const char* group : {"/Units", "/InternalCodeUnits"}) {
    const std::vector<std::string> five{"Unit current in cgs (U_I)", "Unit length in cgs (U_L)",
                                        "Unit mass in cgs (U_M)", "Unit temperature in cgs (U_T)",
                                        "Unit time in cgs (U_t)"};
    EXPECT_EQ(sorted(attr_names(f.file, group)), five) << group;
    for (const std::string& name : five)
      expect_type(f.file, group, name.c_str(), H5T_FLOAT, 8, 1, 1);
    const auto unit = [&](const char* name) { return attr_doubles(f.file, group, name)[0]; };
    EXPECT_EQ(unit("Unit mass in cgs (U_M)"), 1e10 * constants::solar_mass_g);
    EXPECT_EQ(unit("Unit length in cgs (U_L)"), constants::kiloparsec_cm);
    EXPECT_NEAR(unit("Unit time in cgs (U_t)") / (u.length_cm / 1e5), 1.0, 1e-15);  // t = L / V
    EXPECT_EQ(unit("Unit current in cgs (U_I)"), 1.0);
    EXPECT_EQ(unit("Unit temperature in cgs (U_T)"), 1.0);
  }
}

TEST_F(SwiftSnapshot, SwiftGroupsArePresentAndGadgetOnesAbsent) {
  write_snapshot(dir_ / "snap.hdf5", random_particles(3, 3), swift_info());
  const Opened f(dir_ / "snap.hdf5");
  EXPECT_EQ(member_names(f.file, "/"),
            (std::vector<std::string>{"Code", "Cosmology", "Header", "HydroScheme",
                                      "InternalCodeUnits", "Parameters", "PartType0", "Policy",
                                      "SubgridScheme", "Units"}));
  expect_type(f.file, "/Policy", "cosmological integration", H5T_INTEGER, 4, 0, 1);  // yt: int()
  EXPECT_EQ(attr_doubles(f.file, "/Policy", "cosmological integration")[0], 0.0);
  expect_type(f.file, "/Cosmology", "Cosmological run", H5T_INTEGER, 4, 1, 1);
  EXPECT_EQ(attr_doubles(f.file, "/Cosmology", "Cosmological run")[0], 0.0);
  expect_fixed_string(f.file, "/Parameters", "InitialConditions:periodic");
  EXPECT_EQ(attr_string(f.file, "/Parameters", "InitialConditions:periodic"), "1");
  EXPECT_EQ(attr_string(f.file, "/Parameters", "DesNumNgb"), "32");
  expect_type(f.file, "/HydroScheme", "Adiabatic index", H5T_FLOAT, 8, 1, 1);
  EXPECT_EQ(attr_doubles(f.file, "/HydroScheme", "Adiabatic index")[0], 5.0 / 3.0);
  EXPECT_EQ(attr_string(f.file, "/HydroScheme", "Kernel function"), "cubic-spline");
  EXPECT_EQ(attr_string(f.file, "/Code", "Code"), "psph");
  for (const char* gadget_only : {"Time_GYR", "OmegaLambda", "Flag_DoublePrecision"})
    EXPECT_EQ(H5Aexists_by_name(f.file, "/Header", gadget_only, H5P_DEFAULT), 0) << gadget_only;
}

TEST_F(SwiftSnapshot, OpenBoxIsNotPeriodic) {
  SnapshotInfo info = swift_info();
  info.box = Box{{1.0, 2.0, 0.5}, false};
  write_snapshot(dir_ / "snap.hdf5", random_particles(3, 4), info);
  const Opened f(dir_ / "snap.hdf5");
  EXPECT_EQ(attr_string(f.file, "/Parameters", "InitialConditions:periodic"), "0");
  EXPECT_EQ(attr_doubles(f.file, "/Header", "BoxSize"), (std::vector<double>{1.0, 2.0, 0.5}));
}

// The same table as the GADGET layout under the plural SWIFT names, values bitwise equal.
TEST_F(SwiftSnapshot, DatasetsArePluralAndHoldTheSameData) {
  const Particles p = random_particles(20, 5);
  write_snapshot(dir_ / "swift.hdf5", p, swift_info());
  write_snapshot(dir_ / "gadget.hdf5", p, test_info());
  const Opened swift(dir_ / "swift.hdf5"), gadget(dir_ / "gadget.hdf5");
  const std::vector<std::pair<const char*, const char*>> names{
      {"Coordinates", "Coordinates"}, {"Velocities", "Velocities"}, {"Masses", "Masses"},
      {"InternalEnergies", "InternalEnergy"}, {"Densities", "Density"},
      {"SmoothingLengths", "SmoothingLength"}, {"Pressures", "Pressure"}, {"Entropies", "Entropy"},
      {"NumberOfNeighbours", "NumberOfNeighbours"}, {"ViscosityParameters", "Alpha"}};
  for (const auto& [plural, singular] : names) {
    const std::string s = std::string("/PartType0/") + plural;
    const std::string g = std::string("/PartType0/") + singular;
    EXPECT_TRUE(bitwise_equal(dataset_doubles(swift.file, s), dataset_doubles(gadget.file, g))) << s;
  }
  EXPECT_TRUE(bitwise_equal(dataset_doubles(swift.file, "/PartType0/Densities"), p.density));
  EXPECT_EQ(member_names(swift.file, "/PartType0").size(), names.size() + 1);  // + ParticleIDs
  for (const char* singular :
       {"InternalEnergy", "Density", "SmoothingLength", "Pressure", "Entropy"})
    EXPECT_FALSE(has_link(swift.file, (std::string("/PartType0/") + singular).c_str())) << singular;
}

// Dimensions known independently of the code (docs/snapshot-readers.md, SWIFT; A = P / rho^gamma).
TEST_F(SwiftSnapshot, EveryDatasetCarriesSwiftUnitExponents) {
  struct Expect { const char* name; double m, l, t; };
  const double g = 1.4;  // a non-default gamma, so that A's powers are not the 5/3 ones
  const std::vector<Expect> expected{
      {"Coordinates", 0, 1, 0}, {"Velocities", 0, 1, -1}, {"ParticleIDs", 0, 0, 0},
      {"Masses", 1, 0, 0}, {"InternalEnergies", 0, 2, -2}, {"Densities", 1, -3, 0},
      {"SmoothingLengths", 0, 1, 0}, {"Pressures", 1, -1, -2}, {"Entropies", 1 - g, 3 * g - 1, -2},
      {"NumberOfNeighbours", 0, 0, 0}, {"ViscosityParameters", 0, 0, 0},
      {"Accelerations", 0, 1, -2}, {"RatesOfChangeOfEntropy", 1 - g, 3 * g - 1, -3}};
  SnapshotInfo info = swift_info();
  info.gamma = g;
  info.write_acceleration = info.write_thermal_rate = true;
  write_snapshot(dir_ / "snap.hdf5", random_particles(3, 6), info);
  const Opened f(dir_ / "snap.hdf5");
  const Units u = info.units;
  for (const Expect& e : expected) {
    const std::string path = std::string("/PartType0/") + e.name;
    const char* d = path.c_str();
    ASSERT_TRUE(has_link(f.file, d)) << path;
    // Every attribute ending in "exponent" is one pynbody's SwiftSnap knows a unit for.
    std::vector<std::string> exponents;
    for (const std::string& a : attr_names(f.file, d))
      if (a.ends_with("exponent")) exponents.push_back(a);
    EXPECT_EQ(exponents, (std::vector<std::string>{"U_I exponent", "U_L exponent", "U_M exponent",
                                                   "U_T exponent", "U_t exponent",
                                                   "a-scale exponent", "h-scale exponent"}))
        << path;
    for (const std::string& a : exponents) expect_type(f.file, d, a.c_str(), H5T_FLOAT, 4, 1, 1);
    // float32 holds the exponents to its rounding, 6e-8 relative (4.2 -> 4.19999981).
    EXPECT_NEAR(attr_doubles(f.file, d, "U_M exponent")[0], e.m, 1e-6) << path;
    EXPECT_NEAR(attr_doubles(f.file, d, "U_L exponent")[0], e.l, 1e-6) << path;
    EXPECT_NEAR(attr_doubles(f.file, d, "U_t exponent")[0], e.t, 1e-6) << path;
    for (const char* zero :
         {"U_I exponent", "U_T exponent", "a-scale exponent", "h-scale exponent"})
      EXPECT_EQ(attr_doubles(f.file, d, zero)[0], 0.0) << path << " " << zero;
    const double exact =
        std::pow(u.mass_g, e.m) * std::pow(u.length_cm, e.l) * std::pow(u.time_s(), e.t);
    for (const char* name : {"Conversion factor to CGS (not including cosmological corrections)",
                             "Conversion factor to physical CGS (including cosmological corrections)"})
      EXPECT_NEAR(attr_doubles(f.file, d, name)[0] / exact, 1.0, 1e-13) << path;  // pow roundoff
    expect_fixed_string(f.file, d, "Description");
    EXPECT_EQ(H5Aexists_by_name(f.file, d, "VarDescription", H5P_DEFAULT), 0) << path;
  }
  EXPECT_FALSE(has_link(f.file, "/PartType0/Acceleration"));
}

TEST_F(SwiftSnapshot, RoundTripThroughIcReaderIsBitwise) {
  const Particles p = random_particles(40, 7);
  SnapshotInfo info = swift_info();
  info.box = Box{{6.0, 3.0, 2.0}, true};
  write_snapshot(dir_ / "snap.hdf5", p, info);
  const InitialConditions ic = read_initial_conditions((dir_ / "snap").string());
  expect_ic_round_trip(ic, p, info);
}

TEST_F(SwiftSnapshot, FaultAtAnyStepLeavesNoFile) {
  const Particles p = random_particles(8, 8);
  std::vector<std::string> objects;
  write_snapshot(dir_ / "probe.hdf5", p, swift_info(),
                 [&](const std::string& o) { objects.push_back(o); });
  ASSERT_EQ(objects.size(), 9u + 11u + 1u);  // 9 groups, 11 gas datasets, PartType0
  for (const std::string& victim : objects) {
    const auto fault = [&](const std::string& o) {
      if (o == victim) throw std::runtime_error("injected fault at " + o);
    };
    EXPECT_THROW(write_snapshot(dir_ / "snap.hdf5", p, swift_info(), fault), std::runtime_error);
    EXPECT_FALSE(fs::exists(dir_ / "snap.hdf5")) << victim;
    EXPECT_FALSE(fs::exists(temporary_file_name(dir_ / "snap.hdf5", getpid()))) << victim;
  }
}

TEST(SnapshotFormatParameter, RegistryChoicesAreTheFormatsAndDefaultIsGadget) {
  const params::Spec* spec = params::find_spec("SnapshotFormat");
  ASSERT_NE(spec, nullptr);
  EXPECT_EQ(spec->choices, choice_names(snapshot_format_choices));
  EXPECT_EQ(spec->presence.text, "gadget");
  for (const std::string& name : spec->choices)
    EXPECT_EQ(choice_name(snapshot_format_choices,
                          parse_choice(snapshot_format_choices, name, "SnapshotFormat")),
              name);
  EXPECT_EQ(parse_choice(snapshot_format_choices, "swift", "SnapshotFormat"),
            SnapshotFormat::swift);
  EXPECT_THROW(parse_choice(snapshot_format_choices, "SWIFT", "SnapshotFormat"),
               std::invalid_argument);
}
