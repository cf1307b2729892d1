// Restart sets: the directory protocol leaves a complete set wherever a crash stops it, the
// files of all ranks concatenate in rank order bit for bit, and files that do not belong
// together are refused with one InputError line naming the file.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "psph/app/restart_compatibility.hpp"
#include "psph/app/restart_set.hpp"
#include "psph/params/reader.hpp"
#include "test_restart_fixtures.hpp"

using namespace psph;
using namespace psph::test;

namespace {

constexpr std::size_t n = 50;

class RestartSetTest : public RestartTest {
 protected:
  // Writes the set of step `step` the way the ranks do: rank r owns rows bounds[r] .. bounds[r+1].
  void write_set(long step, std::vector<std::size_t> bounds = {0, n}) {
    begin_restart_set(dir_);
    write_files(new_restart_dir(dir_), step, bounds);
    commit_restart_set(dir_);
  }
  void write_files(const fs::path& set_dir, long step, const std::vector<std::size_t>& bounds) {
    const int ranks = static_cast<int>(bounds.size()) - 1;
    RestartRun run = sample_run(p_);
    run.step = step;
    for (int r = 0; r < ranks; ++r)
      write_restart_file(restart_file_name(set_dir, r),
                         sample_header(p_, ranks, r, bounds[r + 1] - bounds[r]), run, p_, steps_,
                         bounds[r], bounds[r + 1]);
  }
  long step_of_found_set() const {
    return RestartFileReader(restart_file_name(find_restart_set(dir_), 0)).run().step;
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  void expect_refused(const std::string& file, const std::string& detail) const {
    const std::string msg = input_error_of([&] { read_restart_set(dir_ / "restart"); });
    SCOPED_TRACE(msg);
    EXPECT_EQ(msg.rfind((dir_ / "restart" / file).string() + ": ", 0), 0u);
    EXPECT_NE(msg.find(detail), std::string::npos);
  }

  Particles p_ = random_state(n, 4);
  ParticleSteps steps_ = random_steps(n, 5);
};

TEST_F(RestartSetTest, CommitReplacesThePreviousSet) {
  write_set(1);
  write_set(2);
  EXPECT_EQ(entries(), (std::vector<std::string>{"restart"}));
  EXPECT_EQ(find_restart_set(dir_), dir_ / "restart");
  EXPECT_EQ(step_of_found_set(), 2);
}

TEST_F(RestartSetTest, LeftoverOfAnInterruptedWriteIsNeverRead) {
  write_set(1);
  fs::create_directories(new_restart_dir(dir_));
  std::ofstream(restart_file_name(new_restart_dir(dir_), 0)) << "half a file";
  EXPECT_EQ(step_of_found_set(), 1);
  write_set(2);  // begin_restart_set clears it
  EXPECT_EQ(entries(), (std::vector<std::string>{"restart"}));
  EXPECT_EQ(step_of_found_set(), 2);
}

TEST_F(RestartSetTest, CrashBetweenTheRenamesLeavesTheOldSet) {
  write_set(1);
  begin_restart_set(dir_);
  write_files(new_restart_dir(dir_), 2, {0, n});
  fs::rename(dir_ / "restart", dir_ / "restart.old");  // commit's first rename, then the crash
  EXPECT_EQ(find_restart_set(dir_), dir_ / "restart.old");
  EXPECT_EQ(step_of_found_set(), 1);
  write_set(3);
  EXPECT_EQ(entries(), (std::vector<std::string>{"restart"}));
  EXPECT_EQ(step_of_found_set(), 3);
}

TEST_F(RestartSetTest, CrashBeforeTheOldSetIsRemoved) {
  write_set(1);
  write_set(2);
  fs::copy(dir_ / "restart", dir_ / "restart.old", fs::copy_options::recursive);
  EXPECT_EQ(step_of_found_set(), 2);  // restart/ wins over restart.old/
  write_set(3);
  EXPECT_EQ(entries(), (std::vector<std::string>{"restart"}));
  EXPECT_EQ(step_of_found_set(), 3);
}

TEST_F(RestartSetTest, NoSetIsAnInputError) {
  const std::string msg = input_error_of([&] { find_restart_set(dir_); });
  EXPECT_EQ(msg.rfind((dir_ / "restart").string() + ": no restart set", 0), 0u) << msg;
}

TEST_F(RestartSetTest, FilesOfAllRanksConcatenateInRankOrder) {
  write_set(7, {0, 16, 16, 33, n});  // four ranks, one of them without particles
  const RestartSet set = read_restart_set(dir_ / "restart");
  EXPECT_EQ(set.header.num_ranks, 4);
  EXPECT_EQ(set.run.step, 7);
  expect_same_state(set.particles, p_);
  EXPECT_EQ(set.steps.bin, steps_.bin);
  EXPECT_EQ(set.steps.begin, steps_.begin);
  EXPECT_EQ(set.steps.end, steps_.end);
}

TEST_F(RestartSetTest, MissingFile) {
  write_set(1, {0, 20, 35, n});
  fs::remove(dir_ / "restart" / "restart.2");
  expect_refused("restart.2", "missing: the set has 3 files");
}

TEST_F(RestartSetTest, FileOfAnotherSet) {
  write_set(1, {0, 20, n});
  fs::create_directories(dir_ / "other");
  write_files(dir_ / "other", 2, {0, 20, n});
  fs::copy_file(dir_ / "other" / "restart.1", dir_ / "restart" / "restart.1",
                fs::copy_options::overwrite_existing);
  expect_refused("restart.1", "from another restart set");
}

TEST_F(RestartSetTest, FilesSwapped) {
  write_set(1, {0, 20, n});
  fs::rename(dir_ / "restart" / "restart.1", dir_ / "restart" / "tmp");
  fs::rename(dir_ / "restart" / "restart.0", dir_ / "restart" / "restart.1");
  fs::rename(dir_ / "restart" / "tmp", dir_ / "restart" / "restart.0");
  expect_refused("restart.0", "/Header attribute Rank: 1, expected 0");
}

TEST_F(RestartSetTest, MassesThatDoNotSumToTotalMass) {
  const RestartHeader h = sample_header(p_, 1, 0, n);
  p_.mass[3] *= 1.0 + 1e-12;  // total changed by ~2e-14 relative: far above the 9e-16 allowed
  begin_restart_set(dir_);
  write_restart_file(restart_file_name(new_restart_dir(dir_), 0), h, sample_run(p_), p_, steps_,
                     0, n);
  commit_restart_set(dir_);
  const std::string msg = input_error_of([&] { read_restart_set(dir_ / "restart"); });
  EXPECT_NE(msg.find("the particle masses sum to"), std::string::npos) << msg;
}

// A set written inside an output interval ending at 0.0204541 (sample_run), or at its end.
TEST_F(RestartSetTest, TimeMaxMayNotEndBeforeTheSetsInterval) {
  write_set(1);
  RestartSet set = read_restart_set(dir_ / "restart");
  auto params = [&](const char* time_max) {
    return params::parse_params(fmt::format("InitCondFile ic\nOutputDir out\nTimeMax {}\n"
                                            "SphFormulation pressure-entropy\n",
                                            time_max),
                                "run.param");
  };
  set.header.physics_keys = physics_keys_text(params("1"));
  EXPECT_NO_THROW(check_restart_compatible(params("0.0204541"), set));
  std::string msg = input_error_of([&] { check_restart_compatible(params("0.02"), set); });
  EXPECT_EQ(msg.rfind("run.param:3: TimeMax: 0.02 is before 0.0204541, the end of", 0), 0u) << msg;
  set.run.now = Timeline::ticks;  // written at the end of the interval, at time 0.0123...
  EXPECT_NO_THROW(check_restart_compatible(params("0.02"), set));
  msg = input_error_of([&] { check_restart_compatible(params("0.01"), set); });
  EXPECT_NE(msg.find("TimeMax: 0.01 is before 0.012345678901234568, the time of"),
            std::string::npos) << msg;
}

// The set's particles hold the optional fields its header names, and a run needing others is
// refused (a gravity run's set cannot continue without gravity, nor the other way round).
TEST_F(RestartSetTest, ASetOfOtherOptionalFieldsIsRefused) {
  write_set(1);
  const RestartSet set = read_restart_set(dir_ / "restart");
  EXPECT_EQ(set.particles.optional, OptionalFields::all());
  EXPECT_EQ(set.particles.potential.size(), set.particles.size());
  EXPECT_NO_THROW(check_restart_fields(set, OptionalFields::all()));
  const std::string msg =
      input_error_of([&] { check_restart_fields(set, {.gravity = true, .long_range = true}); });
  EXPECT_EQ(msg, (dir_ / "restart").string() +
                     ": OptionalFields: the restart set holds the fields of [driving isothermal "
                     "gravity long_range], but the parameters need those of [gravity long_range]");
}

}  // namespace
