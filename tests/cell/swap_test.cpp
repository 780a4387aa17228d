// A dual-blade swap against a sum written out here from its segments' own limits, and its rules
// (docs/cell-spec.md, "takt swap").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/input_error.hpp"
#include "support/test_cell.hpp"
#include "takt/cell/swap_design.hpp"
#include "takt/design/move_scaling.hpp"
#include "takt/profile/synchronization.hpp"

namespace takt {
namespace {

Cell dual_blade_cell(double b_angle) {
  Cell c = test::test_cell();
  c.blades = {{"A", 0.0, 0.0}, {"B", b_angle, 12.0}};
  return c;
}

double time_optimal(double distance, const MotionLimits& l) {
  return limit_driven_profile(ProfileKind::kTimeOptimal, distance, l).duration();
}

TEST(Swap, TheSequentialSwapIsItsSegmentsInTurnAndTheDesignIsFasterWithinTheRules) {
  const Cell cell = dual_blade_cell(0.0);
  const SwapLeg leg = plan_swap(cell, "c", "--station");
  const Station& s = cell.stations[2];
  const SwapDesign d = design_swap(cell, leg, test::quick_search());
  // Stacked blades: A extends empty at the drive's limits, settles, lifts; retracts with its wafer
  // at the slip-safe radial limits; z moves the blades' 12 mm apart; B extends with its wafer,
  // settles, lowers; B goes back to the clearance empty.
  const MotionLimits& r = cell.limits[Axis::kR];
  const MotionLimits radial = radial_slip_limits(r, cell.wafer);
  const double run_out = s.radius - cell.home_radius;
  const double sum = time_optimal(run_out, r) + d.sequential.pick_settling +
                     time_optimal(s.stroke, vertical_slip_limits(cell.limits[Axis::kZ], cell.wafer, true)) +
                     time_optimal(run_out, radial) +
                     time_optimal(12.0, vertical_slip_limits(cell.limits[Axis::kZ], cell.wafer, false)) +
                     time_optimal(run_out, radial) + d.sequential.place_settling +
                     time_optimal(s.stroke, vertical_slip_limits(cell.limits[Axis::kZ], cell.wafer, false)) +
                     time_optimal(s.radius - s.clearance, r);
  EXPECT_NEAR(d.sequential.swap_time, sum, 1e-9);
  EXPECT_LE(d.designed.swap_time, d.sequential.swap_time);
  EXPECT_LT(d.designed.swap_time, 0.85 * d.sequential.swap_time);
  for (const SwapRun* run : {&d.designed, &d.sequential}) {
    EXPECT_TRUE(run->keep_out.ok) << run->keep_out.violation;
    EXPECT_GE(run->min_slip_margin[0], cell.wafer.safety_factor * (1 - 1e-9));
    EXPECT_GE(run->min_slip_margin[1], cell.wafer.safety_factor * (1 - 1e-9));
    const Path a(run->path.a), b(run->path.b);
    EXPECT_DOUBLE_EQ(a.start()[Axis::kR], cell.home_radius);
    EXPECT_DOUBLE_EQ(b.start()[Axis::kR], cell.home_radius);
    EXPECT_DOUBLE_EQ(a.target()[Axis::kR], cell.home_radius);
    EXPECT_DOUBLE_EQ(b.target()[Axis::kR], s.clearance);
    // B's wafer plane ends where the station places (z + height): lowered to its z.
    EXPECT_NEAR(a.target()[Axis::kZ] + 12.0, s.z, 1e-9);
    EXPECT_NEAR(b.duration(), run->swap_time, 1e-9);
  }
}

TEST(Swap, BackToBackBladesTurnHalfARevolutionEachWay) {
  const Cell cell = dual_blade_cell(std::numbers::pi);
  const SwapLeg leg = plan_swap(cell, "b", "--station");
  const double station = cell.stations[1].theta;
  EXPECT_NEAR(std::remainder(leg.theta_b - (station - std::numbers::pi), 2 * std::numbers::pi), 0.0, 1e-12);
  EXPECT_NEAR(std::remainder(leg.theta_a - station, 2 * std::numbers::pi), 0.0, 1e-12);
  const SwapDesign d = design_swap(cell, leg, test::quick_search());
  EXPECT_TRUE(d.designed.keep_out.ok) << d.designed.keep_out.violation;
  EXPECT_LE(d.designed.swap_time, d.sequential.swap_time);
  const Path a(d.designed.path.a);
  // A points at the station while it picks (its lift), B at the end.
  EXPECT_NEAR(std::remainder(a.axis_at(Axis::kTheta, d.designed.strokes[0].first).position - station,
                             2 * std::numbers::pi),
              0.0, 1e-9);
  EXPECT_NEAR(std::remainder(a.target()[Axis::kTheta] + std::numbers::pi - station, 2 * std::numbers::pi),
              0.0, 1e-9);
}

TEST(Swap, BladesAreCheckedWithTheirFields) {
  test::expect_input_error([&] { (void)plan_swap(test::test_cell(), "c", "--station"); },
                           {"--station", "two blades"});
  Cell c = dual_blade_cell(0.0);
  c.blades[1].name = "C";
  test::expect_input_error([&] { c.validate(); }, {"robot.blade[1].name", "\"B\""});
  c = dual_blade_cell(1.0);
  test::expect_input_error([&] { c.validate(); }, {"robot.blade[1].angle", "0 or π"});
  c = dual_blade_cell(0.0);
  c.blades.pop_back();
  test::expect_input_error([&] { c.validate(); }, {"robot.blade", "two"});
  c = test::frog_leg_test_cell();
  c.blades = dual_blade_cell(0.0).blades;
  test::expect_input_error([&] { c.validate(); }, {"robot.blade", "not modelled yet"});
}

}  // namespace
}  // namespace takt
