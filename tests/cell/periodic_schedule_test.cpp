#include "takt/cell/periodic_schedule.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace takt {
namespace {

// A robot that runs activities of these durations in turn, again each period.
std::vector<Precedence> loop(const std::vector<double>& durations) {
  std::vector<Precedence> rules;
  for (std::size_t a = 0; a < durations.size(); ++a) {
    const std::size_t next = (a + 1) % durations.size();
    rules.push_back({a, next, durations[a], next == 0 ? 1 : 0});
  }
  return rules;
}

TEST(PeriodicSchedule, ALoopAloneRunsBackToBack) {
  const PeriodicSchedule s = solve_periodic_schedule(3, loop({1.0, 2.0, 3.5}), 0.0);
  ASSERT_TRUE(s.feasible);
  EXPECT_DOUBLE_EQ(s.period, 6.5);
  EXPECT_EQ(s.times, (std::vector<double>{0.0, 1.0, 3.0}));
}

TEST(PeriodicSchedule, AProcessLongerThanTheLoopSetsThePeriod) {
  // Activity 0 places a wafer at its end; activity 1 picks it 8 s later at the earliest, in the same
  // period: P ≥ 1 + 8 + the robot's time from 1 back to 0 (2).
  std::vector<Precedence> rules = loop({1.0, 2.0});
  rules.push_back({0, 1, 1.0 + 8.0, 0});
  const PeriodicSchedule s = solve_periodic_schedule(2, rules, 3.0);
  ASSERT_TRUE(s.feasible);
  EXPECT_DOUBLE_EQ(s.period, 11.0);
  EXPECT_DOUBLE_EQ(s.times[1], 9.0);  // the robot waits before 1
}

TEST(PeriodicSchedule, ACycleOverTwoPeriodsCountsHalf) {
  // The pick comes two periods after the place, and the robot's way back to 0 a third:
  // 3P ≥ (1 + 13) + 2.
  std::vector<Precedence> rules = loop({1.0, 2.0});
  rules.push_back({0, 1, 1.0 + 13.0, 2});
  const PeriodicSchedule s = solve_periodic_schedule(2, rules, 3.0);
  ASSERT_TRUE(s.feasible);
  EXPECT_DOUBLE_EQ(s.period, 16.0 / 3.0);
}

TEST(PeriodicSchedule, AnUpperBoundThatHoldsCostsNothing) {
  // Activity 1 starts within 0.5 s of 0's end: it does, back to back.
  std::vector<Precedence> rules = loop({1.0, 2.0});
  rules.push_back({1, 0, -1.5, 0});
  const PeriodicSchedule s = solve_periodic_schedule(2, rules, 0.0);
  ASSERT_TRUE(s.feasible);
  EXPECT_DOUBLE_EQ(s.period, 3.0);
  EXPECT_DOUBLE_EQ(s.times[1], 1.0);
}

TEST(PeriodicSchedule, AnUpperBoundMovesTheWaitWhereItIsAllowed) {
  // Three activities; 2 picks what 0 placed, no sooner than 6 s after 0's end and no later than 6.5 s.
  // The robot's loop is 3 s; 2 may not start more than 0.2 s after 1 ends, so the wait goes before 1.
  std::vector<Precedence> rules = loop({1.0, 1.0, 1.0});
  rules.push_back({0, 2, 1.0 + 6.0, 0});
  rules.push_back({2, 0, -(1.0 + 6.5), 0});
  rules.push_back({2, 1, -(1.0 + 0.2), 0});
  const PeriodicSchedule s = solve_periodic_schedule(3, rules, 0.0);
  ASSERT_TRUE(s.feasible);
  EXPECT_DOUBLE_EQ(s.period, 8.0);  // 7 s from 0's start to 2's, then 2 runs 1 s
  EXPECT_DOUBLE_EQ(s.times[2], 7.0);
  EXPECT_GE(s.times[1], 7.0 - 1.2 - 1e-12);
  EXPECT_LE(s.times[1], 6.0 + 1e-12);
}

TEST(PeriodicSchedule, ABoundNoPeriodKeepsIsAConflict) {
  // 1 comes at least 1 s after 0 but at most 0.5 s after it.
  std::vector<Precedence> rules = loop({1.0, 2.0});
  rules.push_back({1, 0, -0.5, 0});
  const PeriodicSchedule s = solve_periodic_schedule(2, rules, 0.0);
  EXPECT_FALSE(s.feasible);
  std::vector<std::size_t> conflict = s.conflict;
  std::sort(conflict.begin(), conflict.end());
  EXPECT_EQ(conflict, (std::vector<std::size_t>{0, 2}));
}

TEST(PeriodicSchedule, AnUpperBoundAcrossPeriodsCapsThePeriod) {
  // 0 starts again at most 4 s after it started (P ≤ 4), but a process needs P ≥ 5.
  std::vector<Precedence> rules = loop({1.0, 2.0});
  rules.push_back({0, 0, -4.0, -1});
  EXPECT_TRUE(solve_periodic_schedule(2, rules, 0.0).feasible);
  rules.push_back({0, 1, 1.0 + 3.0, 0});
  EXPECT_FALSE(solve_periodic_schedule(2, rules, 0.0).feasible);
}

}  // namespace
}  // namespace takt
