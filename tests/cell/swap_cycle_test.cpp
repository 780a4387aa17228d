// The swap sequence of a dual-blade robot's cycle and its carries, against its order, the dual-blade
// closed form written out here from its own swap and carry times, and the carry's rules recomputed from
// its paths (docs/cell-spec.md, "Cycle"; docs/method.md §23).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "support/input_error.hpp"
#include "support/test_cell.hpp"
#include "takt/cell/carry_design.hpp"
#include "takt/cell/cycle.hpp"
#include "takt/profile/synchronization.hpp"

namespace takt {
namespace {

Cell stacked_cell() {
  Cell c = test::test_cell();
  c.blades = {{"A", 0.0, 0.0}, {"B", 0.0, 12.0}};
  return c;
}

double legs_time(const CycleResult& r) {
  double t = 0.0;
  for (const CycleLeg& l : r.legs) t += l.designed.transfer_time;
  return t;
}

// The dual-blade closed form: max(the robot's legs per wafer, max over steps of (p + the swap's part
// from its start to its place) / chambers), written out from the legs; a chamber's swaps follow one
// another, so its work is their mean when the blades take turns at it.
double closed_form(const Cell& cell, const CycleResult& r, const std::vector<std::string>& steps) {
  double worst = legs_time(r) / r.wafers_per_period;
  for (const std::string& step : steps) {
    double work = 0.0, process = 0.0;
    int chambers = 0;
    for (const Station& s : cell.stations) {
      if ((s.step.empty() ? s.name : s.step) != step) continue;
      ++chambers;
      process = s.process_time;
      double sum = 0.0;
      int swaps = 0;
      for (const CycleLeg& l : r.legs) {
        if (l.kind != "swap" || l.leg.from.name != s.name) continue;
        sum += l.swap->designed.carried[1].second;
        ++swaps;
      }
      work = std::max(work, sum / swaps);
    }
    worst = std::max(worst, (process + work) / chambers);
  }
  return worst;
}

TEST(SwapCycle, EachRoundSwapsAndCarriesStepByStepTheBladesTakingTurns) {
  const Cell cell = stacked_cell();
  const CycleResult r =
      design_cycle(cell, {"a", "b", "c", "a"}, test::schedule_search(), {}, Sequence::kSwap);
  EXPECT_EQ(r.sequence, Sequence::kSwap);
  EXPECT_EQ(r.blades, 2);
  ASSERT_EQ(r.wafers_per_period, 2);  // three swaps a round: the blades pick where they picked after two
  ASSERT_EQ(r.legs.size(), 12u);
  const std::vector<std::string> stations{"a", "b", "c", "a", "b", "c"};
  for (std::size_t i = 0; i < r.legs.size(); ++i) {
    const CycleLeg& l = r.legs[i];
    const CycleLeg& next = r.legs[(i + 1) % r.legs.size()];
    EXPECT_EQ(l.kind, i % 2 == 0 ? "swap" : "carry");
    EXPECT_EQ(l.leg.from.name, stations[i / 2]);
    EXPECT_EQ(l.leg.to.name, next.leg.from.name);
    if (l.kind == "swap") {
      EXPECT_EQ(l.blade, i / 2 % 2 == 0 ? "A" : "B");
      EXPECT_EQ(next.blade, l.blade);  // the picking blade carries the wafer on
    }
    EXPECT_TRUE(l.designed.keep_out.ok) << i << ": " << l.designed.keep_out.violation;
    EXPECT_GE(*l.designed.min_slip_margin, cell.wafer.safety_factor * (1 - 1e-9)) << i;
  }
  EXPECT_NEAR(r.robot_cycle_time, legs_time(r) / 2.0, 1e-9);
  EXPECT_EQ(r.residency_cost, 0.0);
  EXPECT_NEAR(r.cycle_time, closed_form(cell, r, {"b", "c"}), 1e-9 * r.cycle_time);
  // The same blade, at the same θ, ends one leg and starts the next: the trajectory is continuous.
  ASSERT_TRUE(r.blade_trajectory);
  const Path a(r.blade_trajectory->a), b(r.blade_trajectory->b);
  for (const CycleLeg& l : r.legs) {
    const double t = l.start_time + l.designed.transfer_time;
    EXPECT_NEAR(a.axis_at(Axis::kTheta, t).position, l.leg.theta_target, 1e-9);
    EXPECT_GE(std::min(a.axis_at(Axis::kR, t).position, b.axis_at(Axis::kR, t).position),
              cell.home_radius - 1e-9);
  }
}

TEST(SwapCycle, ParallelChambersShareOneSwapAndAProcessBoundStepSetsTheCycle) {
  Cell cell = stacked_cell();
  cell.stations[3] = cell.stations[2];  // d: c's twin at the fourth angle
  cell.stations[3].name = "d";
  cell.stations[3].theta = 1.5 * std::numbers::pi;
  cell = test::with_two_chambers(cell, 60.0);
  // Two swaps a round (b, then c or d), so blade B picks at both chambers: one design serves them.
  const CycleResult r = design_cycle(cell, {"b", "c", "b"}, test::schedule_search(), {}, Sequence::kSwap);
  ASSERT_EQ(r.wafers_per_period, 2);
  ASSERT_EQ(r.legs.size(), 8u);
  EXPECT_EQ(r.bottleneck, "c");
  EXPECT_EQ(r.legs[2].leg.from.name, "c");
  EXPECT_EQ(r.legs[6].leg.from.name, "d");
  EXPECT_EQ(r.legs[2].blade, "B");
  EXPECT_EQ(r.legs[6].blade, "B");
  EXPECT_EQ(r.legs[2].designed.transfer_time, r.legs[6].designed.transfer_time);
  EXPECT_NEAR(r.cycle_time, closed_form(cell, r, {"c"}), 1e-9 * r.cycle_time);
  EXPECT_NEAR(r.cycle_time, (60.0 + r.legs[2].swap->designed.carried[1].second) / 2.0, 1e-9 * r.cycle_time);
}

TEST(SwapCycle, BackToBackBladesTurnOnFromLegToLeg) {
  Cell cell = stacked_cell();
  cell.blades[1].angle = std::numbers::pi;
  const CycleResult r = design_cycle(cell, {"a", "b", "a"}, test::schedule_search(), {}, Sequence::kSwap);
  ASSERT_EQ(r.legs.size(), 4u);
  ASSERT_TRUE(r.blade_trajectory);
  const Path a(r.blade_trajectory->a);  // a path whose θ jumped between legs would not build
  for (const CycleLeg& l : r.legs) {
    EXPECT_TRUE(l.designed.keep_out.ok)
        << l.kind << " " << l.leg.from.name << ": " << l.designed.keep_out.violation;
    const double end = l.start_time + l.designed.transfer_time;
    EXPECT_NEAR(a.axis_at(Axis::kTheta, end).position, l.leg.theta_target, 1e-9);
    if (l.kind != "swap") continue;
    // The picking blade faces the station as it lifts: A along θ, B along θ + π.
    const double lift = l.start_time + l.swap->designed.strokes[0].first;
    const double facing = a.axis_at(Axis::kTheta, lift).position + (l.blade == "A" ? 0.0 : std::numbers::pi);
    EXPECT_NEAR(std::remainder(facing - l.leg.from.theta, 2 * std::numbers::pi), 0.0, 1e-9)
        << l.leg.from.name;
  }
}

// `auto` weighing both sequences of a dual-blade robot is the command's test (tests/cli/cell_test.sh):
// here, the sequences' refusals and `auto` on a single blade.
TEST(SwapCycle, ASwapNeedsTwoBladesAndARouteThatClosesAndAutoOnOneBladeRunsBackward) {
  const Cell cell = stacked_cell();
  test::expect_input_error(
      [&] {
        (void)design_cycle(cell, {"a", "b", "c"}, test::schedule_search(), {}, Sequence::kSwap);
      },
      {"--route", "a route that closes"});
  test::expect_input_error(
      [&] {
        (void)design_cycle(test::test_cell(), {"a", "b", "a"}, test::schedule_search(), {}, Sequence::kSwap);
      },
      {"--sequence", "two blades"});
  const CycleResult r =
      design_cycle(test::test_cell(), {"a", "b", "a"}, test::schedule_search(), {}, Sequence::kAuto);
  EXPECT_EQ(r.sequence, Sequence::kBackward);
  EXPECT_TRUE(r.options.empty());
}

TEST(Carry, TheEmptyBladeClearsBeforeThetaTurnsAndTheWaferKeepsItsMargin) {
  const Cell cell = stacked_cell();
  const Station& from = cell.stations[2];  // c, at π: the turn to a sweeps b or d
  const Station& to = cell.stations[0];
  const CarryLeg leg = plan_carry(cell, from, to, 0, from.theta, "--route");
  EXPECT_NEAR(std::abs(leg.target[Axis::kTheta] - leg.start[Axis::kTheta]), std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(leg.start[Axis::kZ], from.z - 12.0);  // B, empty, just placed at c
  EXPECT_DOUBLE_EQ(leg.target[Axis::kZ], to.z - 12.0);   // B enters a next
  const CarryDesign d = design_carry(cell, leg);
  const double least_clearance = 420.0;  // of the stations swept, c, b or d, and a at the end
  for (const CarryRun* run : {&d.designed, &d.sequential}) {
    EXPECT_TRUE(run->keep_out.ok) << run->keep_out.violation;
    const Path carrier(run->path.a), empty(run->path.b);
    EXPECT_DOUBLE_EQ(empty.start()[Axis::kR], from.clearance);
    EXPECT_DOUBLE_EQ(empty.target()[Axis::kR], cell.home_radius);
    EXPECT_NEAR(carrier.target()[Axis::kTheta], leg.target[Axis::kTheta], 1e-12);
    EXPECT_NEAR(carrier.target()[Axis::kZ], leg.target[Axis::kZ], 1e-12);
    // Sampled: θ still until B is within the least clearance swept; A's wafer at home radius feels
    // r·θ̈ across and r·θ̇² inwards, and keeps μ(g + z̈)/|a| ≥ SF.
    for (double t = 0.0; t <= run->travel_time; t += 1e-3) {
      const MoveState s = carrier.at(t);
      const State& th = s.axes[Axis::kTheta];
      if (std::abs(th.position - leg.start[Axis::kTheta]) > 1e-9)
        EXPECT_LE(empty.axis_at(Axis::kR, t).position, least_clearance + 1e-6) << t;
      const double a = cell.home_radius * std::hypot(th.acceleration, th.velocity * th.velocity);
      if (a > 0.0)
        EXPECT_GE(cell.wafer.friction_coefficient * (cell.wafer.gravity + s.axes[Axis::kZ].acceleration) / a,
                  cell.wafer.safety_factor * (1 - 1e-6))
            << t;
    }
    // No faster than half a turn at θ's drive limits, nor than B's retraction.
    EXPECT_GE(run->travel_time,
              limit_driven_profile(ProfileKind::kTimeOptimal, std::numbers::pi, cell.limits[Axis::kTheta])
                  .duration());
    EXPECT_NEAR(run->carry_time, run->travel_time + run->settling_time, 1e-12);
  }
  EXPECT_LE(d.designed.carry_time, d.sequential.carry_time);
}

}  // namespace
}  // namespace takt
