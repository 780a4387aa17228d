// The cycle's schedule against closed forms written out here from its own leg times: parallel
// chambers, process- and transport-bound, residency limits, slit valves (docs/cell-spec.md, "Cycle").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include "support/input_error.hpp"
#include "support/test_cell.hpp"
#include "takt/cell/cycle.hpp"

namespace takt {
namespace {

double leg_time(const CycleResult& r, std::size_t i) {
  return r.legs[i].designed.transfer_time;
}

double robot_time(const CycleResult& r) {
  double t = 0.0;
  for (std::size_t i = 0; i < r.legs.size(); ++i) t += leg_time(r, i);
  return t;
}

// Stations c and d serve step "c" as two identical chambers.
Cell parallel_cell(double process_time) {
  return test::with_two_chambers(test::test_cell(), process_time);
}

// No resource of the gantt does two things at once within the period.
void expect_no_overlap(const CycleResult& r) {
  std::map<std::string, std::vector<std::pair<double, double>>> by_resource;
  for (const GanttActivity& a : r.gantt) {
    EXPECT_GE(a.start, -1e-12);
    EXPECT_LE(a.end, r.period_time + 1e-9);
    by_resource[a.resource].emplace_back(a.start, a.end);
  }
  for (auto& [resource, spans] : by_resource) {
    std::sort(spans.begin(), spans.end());
    for (std::size_t i = 1; i < spans.size(); ++i)
      EXPECT_LE(spans[i - 1].second, spans[i].first + 1e-9) << resource << " at " << spans[i].first;
  }
}

TEST(CycleSchedule, ParallelChambersTakeTurnsAndAProcessBoundStepSetsTheCycle) {
  const CycleResult r = design_cycle(parallel_cell(40.0), {"a", "b", "c", "a"}, test::schedule_search());
  ASSERT_EQ(r.wafers_per_period, 2);
  ASSERT_EQ(r.legs.size(), 12u);
  // Round 0 serves c, round 1 d; the last empty leg goes to the next round's chamber of step c.
  const char* order[][2] = {{"c", "a"}, {"a", "b"}, {"b", "c"}, {"c", "a"}, {"a", "b"}, {"b", "d"},
                            {"d", "a"}, {"a", "b"}, {"b", "d"}, {"d", "a"}, {"a", "b"}, {"b", "c"}};
  for (std::size_t i = 0; i < r.legs.size(); ++i) {
    EXPECT_EQ(r.legs[i].leg.from.name, order[i][0]) << i;
    EXPECT_EQ(r.legs[i].leg.to.name, order[i][1]) << i;
    EXPECT_EQ(r.legs[i].kind, i % 2 == 0 ? "loaded" : "empty") << i;
  }
  // T = max(robot's round, (p + robot work)/m): a chamber of c stands empty from its pick (c → a)
  // through the empty leg to b until b → c refills it.
  const double work_c = leg_time(r, 0) + leg_time(r, 1) + leg_time(r, 2);
  const double work_d = leg_time(r, 6) + leg_time(r, 7) + leg_time(r, 8);
  const double workload = (40.0 + std::max(work_c, work_d)) / 2.0;
  ASSERT_GT(workload, robot_time(r) / 2.0);
  EXPECT_NEAR(r.cycle_time, workload, 1e-9);
  EXPECT_NEAR(r.period_time, 2.0 * workload, 1e-9);
  EXPECT_NEAR(r.robot_cycle_time, robot_time(r) / 2.0, 1e-9);
  EXPECT_EQ(r.bottleneck, "c");
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_EQ(r.steps[2].stations, (std::vector<std::string>{"c", "d"}));
  EXPECT_NEAR(*r.steps[2].workload, workload, 1e-9);
  expect_no_overlap(r);
  // Each chamber processes 40 s of the period, one wafer.
  std::map<std::string, double> processing;
  for (const GanttActivity& a : r.gantt) {
    if (a.activity == "process") processing[a.resource] += a.end - a.start;
  }
  EXPECT_NEAR(processing["c"], 40.0, 1e-9);
  EXPECT_NEAR(processing["d"], 40.0, 1e-9);
  // The robot's legs and waits fill the period.
  double robot = 0.0;
  for (const GanttActivity& a : r.gantt) {
    if (a.resource == "robot") robot += a.end - a.start;
  }
  EXPECT_NEAR(robot, r.period_time, 1e-9);
}

TEST(CycleSchedule, ATransportBoundCellRunsItsLegsBackToBack) {
  const CycleResult r = design_cycle(parallel_cell(1.0), {"a", "c", "a"}, test::schedule_search());
  ASSERT_EQ(r.wafers_per_period, 2);
  EXPECT_EQ(r.bottleneck, "robot");
  EXPECT_NEAR(r.cycle_time, robot_time(r) / 2.0, 1e-9);
  EXPECT_TRUE(r.robot_waits.empty());
  expect_no_overlap(r);
}

// The number in "… wait at 'b' 5.123456 s at the least".
double least_wait_in(const std::string& message) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(message, m, std::regex("' ([0-9.e+-]+) s at the least"))) << message;
  return m.empty() ? NAN : std::stod(m[1]);
}

TEST(CycleSchedule, AResidencyLimitMovesTheRobotsWaitsOrIsAnErrorWithTheLeastWait) {
  // c (20 s) paces the cell. b's wafer waits from its place (end of a → b, leg 4) through the empty
  // leg to c, the next period's c → a and the empty leg back to b, less its 1 s process, at the least:
  // the robot's waits can all go before c → a's empty leg (leg 3), outside that stretch.
  Cell cell = test::test_cell();
  const CycleResult free = design_cycle(cell, {"a", "b", "c", "a"}, test::schedule_search());
  const double least = leg_time(free, 5) + leg_time(free, 0) + leg_time(free, 1) - 1.0;
  ASSERT_GT(free.residency[0].longest_wait, least + 0.1);  // the earliest schedule waits elsewhere
  cell.stations[1].max_wait = least + 0.05;
  const CycleResult kept = design_cycle(cell, {"a", "b", "c", "a"}, test::schedule_search());
  EXPECT_TRUE(kept.residency_ok);
  EXPECT_EQ(kept.residency[0].station, "b");
  EXPECT_LE(kept.residency[0].longest_wait, least + 0.05 + 1e-9);
  EXPECT_EQ(kept.residency_cost, 0.0);
  EXPECT_NEAR(kept.cycle_time, free.cycle_time, 1e-9);
  for (const GanttActivity& a : kept.gantt) {
    if (a.resource == "b" && a.activity == "wait") EXPECT_LE(a.end - a.start, least + 0.05 + 1e-9);
  }
  cell.stations[1].max_wait = least - 0.05;
  const std::string message = test::input_error_of([&] {
    (void)design_cycle(cell, {"a", "b", "c", "a"}, test::schedule_search());
  });
  EXPECT_NE(message.find("station[1].max_wait"), std::string::npos) << message;
  EXPECT_NEAR(least_wait_in(message), least, 2e-6);
}

// When r crosses a clearance within a leg's path, found by a dense scan: the first instant within
// it (leaving) or the last beyond it (entering), to the scan's step.
double crossing_by_scan(const CycleLeg& leg, double clearance, bool leaving) {
  const Path path(leg.designed.path);
  constexpr double kStep = 1e-5;
  const auto steps = std::size_t(path.duration() / kStep);
  if (leaving) {
    for (std::size_t i = 0; i <= steps; ++i) {
      if (path.axis_at(Axis::kR, double(i) * kStep).position <= clearance) return double(i) * kStep;
    }
  } else {
    for (std::size_t i = steps + 1; i-- > 0;) {
      if (path.axis_at(Axis::kR, double(i) * kStep).position <= clearance) return double(i) * kStep;
    }
  }
  return NAN;
}

TEST(CycleSchedule, AValvedChamberProcessesWithItsBladeOutAndItsValveShut) {
  Cell cell = test::test_cell();
  constexpr double kValve = 0.5;
  cell.stations[2].valve_time = kValve;
  const CycleResult r = design_cycle(cell, {"a", "b", "c", "a"}, test::schedule_search());
  const double clearance = cell.stations[2].clearance;
  // From the blade's entry in the empty leg b → c (leg 5) through c → a, a → b, b → c to its exit in
  // the empty leg c → a (leg 3), and the valve's two strokes.
  const double work = (leg_time(r, 5) - crossing_by_scan(r.legs[5], clearance, false)) + leg_time(r, 0) +
                      leg_time(r, 1) + leg_time(r, 2) + crossing_by_scan(r.legs[3], clearance, true) +
                      2.0 * kValve;
  EXPECT_NEAR(*r.steps[2].robot_work, work, 2e-5);
  EXPECT_EQ(r.bottleneck, "c");
  EXPECT_NEAR(r.cycle_time, 20.0 + *r.steps[2].robot_work, 1e-9);
  expect_no_overlap(r);
}

TEST(CycleSchedule, StepsAndSequencesAreCheckedWithTheirFields) {
  Cell cell = parallel_cell(40.0);
  cell.stations[3].process_time = 30.0;
  test::expect_input_error([&] { cell.validate(); }, {"station[3].process_time", "step 'c'"});
  cell = parallel_cell(40.0);
  test::expect_input_error(
      [&] {
        (void)design_cycle(cell, {"a", "d", "a"}, test::schedule_search());
      },
      {"--route", "'d' is a station of step 'c'"});
  test::expect_input_error(
      [&] {
        (void)design_cycle(cell, {"a", "c", "a"}, test::schedule_search(), {}, Sequence::kSwap);
      },
      {"--sequence", "two blades"});
  cell.stations[0].step = "d";
  test::expect_input_error([&] { cell.validate(); }, {"station[3].name 'd'", "station[0]"});
}

}  // namespace
}  // namespace takt
