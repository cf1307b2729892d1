// What the step boundary relies on: the particle-count and mass invariant, the schedule of
// periodic restart sets, the stop signals, and the conservation log a restart continues.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <csignal>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "psph/app/conservation_log.hpp"
#include "psph/app/particle_totals.hpp"
#include "psph/app/restart_log.hpp"
#include "psph/app/restart_schedule.hpp"
#include "psph/app/restart_signals.hpp"
#include "test_restart_fixtures.hpp"

using namespace psph;
using namespace psph::test;

namespace {

Particles with_masses(const std::vector<double>& masses) {
  Particles p;
  p.resize(masses.size());
  p.mass = masses;
  return p;
}

std::string run_error_of(const ParticleTotals& start, const ParticleTotals& now) {
  try {
    check_particle_totals(start, now, 5, 0.25);
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}

TEST(ParticleTotals, CompensatedSumIsExactWherePlainSummationLosesEverything) {
  // Neumaier's example: 1 + 1e100 + 1 - 1e100 = 2; plain left-to-right summation gives 0.
  const ParticleTotals t = particle_totals(with_masses({1.0, 1e100, 1.0, -1e100}));
  EXPECT_EQ(t.count, 4u);
  EXPECT_EQ(t.mass, 2.0);
}

TEST(ParticleTotals, AnyOrderAgreesAndAnyLossShows) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  std::vector<double> m(100000);
  for (double& x : m) x = uniform(rng) * 1e-5;
  const ParticleTotals start = particle_totals(with_masses(m));
  std::shuffle(m.begin(), m.end(), rng);
  const ParticleTotals shuffled = particle_totals(with_masses(m));
  EXPECT_TRUE(same_total_mass(start.mass, shuffled.mass));  // reordering is not a change
  EXPECT_EQ(run_error_of(start, shuffled), "");
  m[17] *= 1.0 + 1e-9;  // one mass changed by 1e-9: the total by ~1e-14 relative
  EXPECT_FALSE(same_total_mass(start.mass, particle_totals(with_masses(m)).mass));
  m.pop_back();
  EXPECT_EQ(run_error_of(start, particle_totals(with_masses(m))),
            "step 5, time 0.25: particle count changed from 100000 to 99999");
}

TEST(ParticleTotals, MassChangeNamesBothValues) {
  EXPECT_EQ(run_error_of({3, 1.5}, {3, 1.25}),
            "step 5, time 0.25: total mass changed from 1.5 to 1.25");
  EXPECT_NE(run_error_of({3, 1.5}, {3, std::nan("")}), "");
}

TEST(RestartSchedule, EveryNStepsCountsFromTheStartOfTheRun) {
  RestartSchedule schedule(3600.0, 5);
  EXPECT_TRUE(schedule.due(10));
  EXPECT_FALSE(schedule.due(11));
  EXPECT_FALSE(RestartSchedule(3600.0, 0).due(10));  // 0: never by step count
}

TEST(RestartSchedule, WallClockIntervalRestartsAfterEachSet) {
  RestartSchedule schedule(0.05, 0);
  EXPECT_FALSE(schedule.due(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  EXPECT_TRUE(schedule.due(2));
  schedule.written();
  EXPECT_FALSE(schedule.due(3));
}

TEST(StopSignals, AreRecordedNotActedOn) {
  install_stop_signal_handlers();
  EXPECT_EQ(received_stop_signal(), 0);
  std::raise(SIGUSR1);
  EXPECT_EQ(received_stop_signal(), SIGUSR1);
  std::raise(SIGTERM);  // the process goes on
  EXPECT_EQ(received_stop_signal(), SIGTERM);
  EXPECT_STREQ(stop_signal_name(SIGTERM), "SIGTERM");
  EXPECT_STREQ(stop_signal_name(SIGUSR1), "SIGUSR1");
}

// A second SIGTERM or SIGINT (a SIGUSR1 before does not count) ends the process at once.
TEST(StopSignalsDeathTest, ASecondTerminateSignalEndsTheProcessAtOnce) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  for (const int signal : {SIGTERM, SIGINT}) {
    EXPECT_EXIT(
        {
          install_stop_signal_handlers();
          std::raise(SIGUSR1);
          std::raise(signal);
          std::raise(signal);
          std::exit(0);
        },
        ::testing::ExitedWithCode(exit_forced_stop), "second SIG(TERM|INT): ended at once");
  }
}

ConservedTotals awkward_totals(int k) {
  ConservedTotals t;
  t.kinetic = 1.0 / 3.0 + k, t.thermal = 1e-300 * (k + 1), t.total = t.kinetic + t.thermal;
  t.momentum = {-0.1 * k, 2.0 / 7.0, 1e20};
  t.angular_momentum = {std::nextafter(1.0, 2.0), -0.0, 123456.789};
  t.entropy = 6.02214076e23 / (k + 1);
  return t;
}

std::string read_text(const fs::path& file) {
  std::ostringstream s;
  s << std::ifstream(file).rdbuf();
  return s.str();
}

class ConservationRows : public RestartTest {};

TEST_F(ConservationRows, RowsUpToTheSetComeBackByteForByte) {
  const fs::path log = dir_ / "conservation.txt", up_to_2 = dir_ / "up_to_2.txt";
  {
    ConservationLog full(log), part(up_to_2);
    for (int k = 0; k < 5; ++k) {
      full.append(k, 0.1 * k, 1.0 / 7.0, awkward_totals(k));
      if (k <= 2) part.append(k, 0.1 * k, 1.0 / 7.0, awkward_totals(k));
    }
  }
  const std::vector<ConservationRow> rows = read_conservation_rows(log, 2);
  ASSERT_EQ(rows.size(), 3u);
  const fs::path again = dir_ / "again.txt";
  {
    ConservationLog continued(again);
    for (const ConservationRow& r : rows) continued.append(r.step, r.time, r.dt, r.totals);
  }
  EXPECT_EQ(read_text(again), read_text(up_to_2));
}

TEST_F(ConservationRows, ACutLastRowAndAMissingFileGiveNoRows) {
  const fs::path log = dir_ / "conservation.txt";
  {
    ConservationLog full(log);
    full.append(0, 0.0, 0.0, awkward_totals(0));
  }
  std::ofstream(log, std::ios::app) << "0.5 1.25 0.75";  // a row cut off by a crash
  EXPECT_EQ(read_conservation_rows(log, 100).size(), 1u);
  EXPECT_TRUE(read_conservation_rows(dir_ / "none.txt", 100).empty());
}

}  // namespace
