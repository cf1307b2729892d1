// One restart file: every field, step and scalar comes back bit for bit; every defect of a file
// is one InputError line naming the file and the object; the stepper takes the state back.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <set>
#include <string>

#include "psph/app/restart_file.hpp"
#include "psph/timestep/hierarchical_stepper.hpp"
#include "test_restart_fixtures.hpp"

using namespace psph;
using namespace psph::test;

namespace {

constexpr std::size_t n = 40, first = 10, last = 33;  // the file holds rows [10, 33)

class RestartFile : public RestartTest {
 protected:
  void SetUp() override {
    RestartTest::SetUp();
    file_ = dir_ / "restart.0";
    header_ = sample_header(p_, 1, 0, last - first);
  }
  void write() const {
    write_restart_file(file_, header_, sample_run(p_), p_, steps_, first, last);
  }
  // The InputError of opening the file and reading all of it.
  std::string read_error() const {
    return input_error_of([&] {
      const RestartFileReader reader(file_);
      Particles p;
      p.resize(last - first);
      ParticleSteps s;
      s.resize(last - first);
      reader.read_into(p, s, 0);
    });
  }
  void expect_error(const std::string& detail) const {
    const std::string msg = read_error();
    SCOPED_TRACE(msg);
    EXPECT_EQ(msg.rfind(file_.string() + ": ", 0), 0u);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
    EXPECT_NE(msg.find(detail), std::string::npos);
  }

  Particles p_ = random_state(n, 1);
  ParticleSteps steps_ = random_steps(n, 2);
  RestartHeader header_;
  fs::path file_;
};

TEST(ParticleFieldNames, NameEveryVisitedFieldOnce) {
  Particles p;
  hold_optional_fields(p, OptionalFields::all());
  p.resize(1);
  std::vector<const void*> visited, visited_const;
  p.for_each_field([&](auto& field) { visited.push_back(&field); });
  std::as_const(p).for_each_field([&](const auto& field) { visited_const.push_back(&field); });
  EXPECT_EQ(visited.size(), Particles::field_names.size());
  EXPECT_EQ(visited, visited_const);
  const std::set<std::string> unique(Particles::field_names.begin(), Particles::field_names.end());
  EXPECT_EQ(unique.size(), Particles::field_names.size());
}

// A set without the optional physics (no driving, adiabatic, no gravity) holds none of their
// fields, visits only the others and gives the memory back when they are dropped.
TEST(ParticleFieldNames, AHydroSetHoldsNoOptionalField) {
  Particles p;
  p.resize(5);
  std::size_t visited = 0;
  p.for_each_field([&](auto&) { ++visited; });
  EXPECT_EQ(visited, Particles::field_names.size() - 10);  // drive_acc, acc_pm: 3 each; 4 more
  EXPECT_EQ(held_field_names(p).size(), visited);
  EXPECT_TRUE(p.drive_acc[0].empty() && p.heat_removed.empty() && p.potential.empty());
  hold_optional_fields(p, {.gravity = true, .long_range = true});
  EXPECT_EQ(p.potential, std::vector<double>(5, 0.0));
  EXPECT_EQ(p.acc_pm[2].size(), 5u);
  EXPECT_TRUE(p.drive_acc[0].empty() && p.heat_removed.empty());
  hold_optional_fields(p, {});
  EXPECT_EQ(p.potential.capacity() + p.acc_pm[2].capacity() + p.grav_acc_old.capacity(), 0u);
}

TEST(OptionalFieldsText, EverySetRoundTripsAndUnknownWordsAreRefused) {
  for (int bits = 0; bits < 16; ++bits) {
    const OptionalFields f{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0};
    EXPECT_EQ(optional_fields_from_text(to_text(f)), f) << to_text(f);
  }
  EXPECT_EQ(to_text({}), "");
  EXPECT_EQ(to_text({.isothermal = true, .gravity = true}), "isothermal gravity");
  EXPECT_FALSE(optional_fields_from_text("gravity magnetism"));
}

// A hydro run's set: no dataset of an optional field, and it reads back as such.
TEST_F(RestartFile, WithoutOptionalFieldsNoneIsSaved) {
  p_ = random_state(n, 1, {});
  header_ = sample_header(p_, 1, 0, last - first);
  write();
  for (const char* absent : {"drive_acc.x", "acc_pm.z", "heat_removed", "potential",
                             "grav_acc_old", "potential_pm"})
    EXPECT_FALSE(has_link(file_, ("/Particles/" + std::string(absent)).c_str())) << absent;
  EXPECT_TRUE(has_link(file_, "/Particles/vel_pred.z"));
  Particles p;
  hold_optional_fields(p, OptionalFields::all());  // made to hold the file's fields
  p.resize(last - first);
  ParticleSteps s;
  s.resize(last - first);
  RestartFileReader(file_).read_into(p, s, 0);
  EXPECT_TRUE(p.potential.empty());
  expect_same_state(p, slice(p_, first, last - first));
}

TEST_F(RestartFile, UnknownOptionalFields) {
  write();
  set_string_attribute(file_, "Header", "OptionalFields", "gravity magnetism");
  expect_error("/Header attribute OptionalFields: 'gravity magnetism' names an unknown field set");
}

TEST_F(RestartFile, MissingOptionalField) {
  write();
  const hid_t f = H5Fopen(file_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, "/Particles/potential_pm", H5P_DEFAULT);
  H5Fclose(f);
  expect_error("/Particles/potential_pm");
}

TEST_F(RestartFile, RoundTripIsBitwise) {
  write();
  const RestartFileReader reader(file_);
  const RestartHeader& h = reader.header();
  EXPECT_EQ(h.format_version, restart_format_version);
  EXPECT_EQ(h.code_version, "test");
  EXPECT_EQ(h.num_ranks, 1);
  EXPECT_EQ(h.total_particles, n);
  EXPECT_EQ(h.particles_in_file, last - first);
  EXPECT_EQ(h.total_mass, header_.total_mass);
  EXPECT_EQ(h.physics_keys, header_.physics_keys);
  const RestartRun want = sample_run(p_), got = reader.run();
  EXPECT_EQ(got.time, want.time);
  EXPECT_EQ(got.step, want.step);
  EXPECT_EQ(got.snapshot_number, want.snapshot_number);
  EXPECT_EQ(got.next_snapshot_time, want.next_snapshot_time);
  EXPECT_EQ(got.particle_updates, want.particle_updates);
  EXPECT_EQ(got.segment_begin, want.segment_begin);
  EXPECT_EQ(got.segment_end, want.segment_end);
  EXPECT_EQ(got.now, want.now);
  EXPECT_EQ(got.pm_begin, want.pm_begin);
  EXPECT_EQ(got.pm_end, want.pm_end);
  EXPECT_EQ(got.box.size, want.box.size);
  EXPECT_EQ(got.box.periodic, want.box.periodic);
  EXPECT_EQ(got.start.count, want.start.count);
  EXPECT_EQ(got.start.mass, want.start.mass);

  Particles p;
  p.resize(last - first);
  ParticleSteps s;
  s.resize(last - first);
  reader.read_into(p, s, 0);
  expect_same_state(p, slice(p_, first, last - first));
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(s.bin[k], steps_.bin[first + k]);
    EXPECT_EQ(s.begin[k], steps_.begin[first + k]);
    EXPECT_EQ(s.end[k], steps_.end[first + k]);
  }
}

TEST_F(RestartFile, ReadsIntoItsRowsOfLargerArrays) {
  write();
  const std::size_t offset = 5, size = 30;
  Particles p;
  p.resize(size);
  ParticleSteps s;
  s.resize(size);
  RestartFileReader(file_).read_into(p, s, offset);
  expect_same_state(slice(p, offset, last - first), slice(p_, first, last - first));
  EXPECT_EQ(p.id[offset - 1], 0u);  // rows outside the file's are untouched
  EXPECT_EQ(p.id[offset + last - first], 0u);
  EXPECT_EQ(s.end[offset], steps_.end[first]);
}

TEST_F(RestartFile, MissingFile) { expect_error("missing"); }

TEST_F(RestartFile, NotHdf5) {
  std::ofstream(file_) << "restart";
  expect_error("not an HDF5 restart file");
}

TEST_F(RestartFile, Truncated) {
  write();
  fs::resize_file(file_, fs::file_size(file_) - 100);
  expect_error("truncated");
}

TEST_F(RestartFile, OtherFormatVersion) {
  write();
  set_int_attribute(file_, "Header", "FormatVersion", restart_format_version + 1);
  expect_error(fmt::format("/Header attribute FormatVersion: restart format {}, but psph",
                           restart_format_version + 1));
}

TEST_F(RestartFile, RankOutsideTheSet) {
  write();
  set_int_attribute(file_, "Header", "Rank", 1);
  expect_error("/Header attribute Rank: 1 outside [0, 0]");
}

TEST_F(RestartFile, MissingAttribute) {
  write();
  const hid_t f = H5Fopen(file_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Adelete_by_name(f, "Run", "TimelineTick", H5P_DEFAULT);
  H5Fclose(f);
  expect_error("/Run attribute TimelineTick: missing");
}

TEST_F(RestartFile, PmStepEndingBeforeItBegins) {
  write();
  set_int_attribute(file_, "Run", "PMStepEnd", 5);  // the sample's step begins at ticks - 4
  expect_error("/Run attribute PMStepEnd: 5 outside [");
}

TEST_F(RestartFile, ChecksumOfOtherKeys) {
  header_.physics_checksum = keys_checksum("SphFormulation pressure-energy\n");
  write();
  expect_error("/Header attribute PhysicsKeysChecksum: does not match PhysicsKeys");
}

TEST_F(RestartFile, IdsOtherThanParticlesInFile) {
  write();
  replace_with_short_dataset(file_, "/Particles/id", 3);
  expect_error("/Particles/id: 3 rows, but ParticlesInFile is 23");
}

TEST_F(RestartFile, ShortField) {
  write();
  replace_with_short_dataset(file_, "/Particles/mass", 3);
  expect_error("/Particles/mass: 3 values, expected 23");
}

TEST_F(RestartFile, StepOffTheTimeline) {
  steps_.bin[first + 4] = Timeline::max_bin + 1;
  write();
  expect_error("/Steps: row 4: step");
}

TEST_F(RestartFile, UnwritableDestinationIsARunError) {
  const fs::path nowhere = dir_ / "no_such_dir" / "restart.0";
  try {
    write_restart_file(nowhere, header_, sample_run(p_), p_, steps_, first, last);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(nowhere.string() + ": cannot create file", 0), 0u);
  }
}

// A rank's saved halo: 3 ranks, the owned rows [first, last) and the ghosts behind them.
DomainState sample_domain(const Particles& all) {
  DomainState d;
  d.owned = last - first;
  d.halo_margin = 1.375;
  HaloState& h = d.halo;
  h.built = true;
  h.owned = d.owned;
  h.ghosts = n - last;
  h.coverage = 0.1234567890123;
  h.skin = 0.0123456789;
  h.h_at_build.assign(all.h.begin() + first, all.h.begin() + last);
  for (int a = 0; a < 3; ++a)
    h.pos_at_build[a].assign(all.vel[a].begin(), all.vel[a].begin() + (last - first));
  h.send = {{0, 5, 22}, {}, {1, 2, 3, 4, 21}};
  h.recv_counts = {4, 0, 3};
  return d;
}

class RestartLocalFile : public RestartFile {
 protected:
  void SetUp() override {
    RestartFile::SetUp();
    header_ = sample_header(p_, 3, 0, last - first);
  }
  void write_local() const {
    write_restart_file(file_, header_, sample_run(p_), p_, steps_, first, last, domain_);
  }
  std::string local_error() const {
    return input_error_of([&] {
      Particles p;
      ParticleSteps s;
      RestartFileReader(file_).read_local(p, s);
    });
  }
  DomainState domain_ = sample_domain(p_);
};

TEST_F(RestartLocalFile, OwnedGhostsAndDomainStateComeBackBitwise) {
  write_local();
  Particles p;
  ParticleSteps s;
  const DomainState got = RestartFileReader(file_).read_local(p, s);
  expect_same_state(p, slice(p_, first, n - first));  // owned [10, 33), then ghosts [33, 40)
  EXPECT_EQ(s.end, std::vector<Tick>(steps_.end.begin() + first, steps_.end.end()));
  EXPECT_EQ(s.bin, std::vector<int>(steps_.bin.begin() + first, steps_.bin.end()));
  EXPECT_EQ(got.owned, domain_.owned);
  EXPECT_EQ(got.halo_margin, domain_.halo_margin);
  EXPECT_EQ(got.halo.built, true);
  EXPECT_EQ(got.halo.owned, domain_.halo.owned);
  EXPECT_EQ(got.halo.ghosts, domain_.halo.ghosts);
  EXPECT_EQ(got.halo.coverage, domain_.halo.coverage);
  EXPECT_EQ(got.halo.skin, domain_.halo.skin);
  EXPECT_EQ(std::memcmp(got.halo.h_at_build.data(), domain_.halo.h_at_build.data(),
                        domain_.owned * sizeof(double)), 0);  // NaN payloads compare as bits
  for (int a = 0; a < 3; ++a)
    EXPECT_EQ(std::memcmp(got.halo.pos_at_build[a].data(), domain_.halo.pos_at_build[a].data(),
                          domain_.owned * sizeof(double)), 0);
  EXPECT_EQ(got.halo.send, domain_.halo.send);
  EXPECT_EQ(got.halo.recv_counts, domain_.halo.recv_counts);
}

TEST_F(RestartLocalFile, OneRankStateHasNoHalo) {
  domain_ = {.owned = last - first, .halo_margin = 1.1, .halo = {}};
  header_ = sample_header(p_, 1, 0, last - first);
  write_local();
  Particles p;
  ParticleSteps s;
  const DomainState got = RestartFileReader(file_).read_local(p, s);
  EXPECT_EQ(p.size(), last - first);
  EXPECT_FALSE(got.halo.built);
  EXPECT_TRUE(got.halo.send.empty() && got.halo.recv_counts.empty());
}

TEST_F(RestartLocalFile, DomainStateThatDoesNotFitTheFileIsRefused) {
  domain_.halo.send[2].back() = last - first;  // one beyond the owned particles
  write_local();
  EXPECT_NE(local_error().find("/Domain/SendLists: an index beyond the 23 owned"),
            std::string::npos);
  domain_ = sample_domain(p_);
  domain_.halo.recv_counts = {4, 1, 3};  // 8 ghosts received, 7 in the file
  write_local();
  EXPECT_NE(local_error().find("/Domain/RecvCounts: not summing to GhostsInFile 7"),
            std::string::npos);
  domain_ = sample_domain(p_);
  write_local();
  replace_with_short_dataset(file_, "/Ghosts/id", 6);
  EXPECT_NE(local_error().find("/Ghosts/id: 6 rows, but /Domain GhostsInFile is 7"),
            std::string::npos);
  write_local();
  replace_with_short_dataset(file_, "/Domain/HAtBuild", 22);
  EXPECT_NE(local_error().find("/Domain/HAtBuild: 22 values, expected 23"), std::string::npos);
}

TEST(HierarchicalStepperRestore, GivesBackTheSavedState) {
  HierarchicalStepper stepper(TimestepConfig{}, HydroConfig{}, Box{}, 6);
  // Owned particles and ghosts, or a new decomposition's: not the count it was built for.
  const ParticleSteps saved = random_steps(9, 3);
  stepper.restore(Timeline(0.25, 0.5), 12345, saved);
  EXPECT_EQ(stepper.timeline().begin(), 0.25);
  EXPECT_EQ(stepper.timeline().end(), 0.5);
  EXPECT_EQ(stepper.now(), 12345);
  EXPECT_EQ(stepper.steps().end, saved.end);
  EXPECT_EQ(stepper.steps().bin, saved.bin);
  EXPECT_EQ(stepper.active(), saved.active_at(12345));
}

}  // namespace
