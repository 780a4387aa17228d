#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "support/input_error.hpp"
#include "support/polar_wafer.hpp"
#include "support/test_cell.hpp"
#include "takt/cell/transfer_design.hpp"
#include "takt/export/move_csv.hpp"
#include "takt/report/cell_json.hpp"

namespace takt {
namespace {

using test::quick_search;
using test::test_cell;

constexpr double kPi = std::numbers::pi;

TransferLeg leg(const Cell& c, const char* from, const char* to, bool loaded = true) {
  return plan_leg(c, c.station(from, "from"), c.station(to, "to"), loaded, std::nullopt, "to");
}

TEST(TransferLeg, TurnsTheShorterWayATiePositive) {
  const Cell c = test_cell();
  EXPECT_NEAR(leg(c, "a", "d").theta_target, -kPi / 2, 1e-12);
  EXPECT_TRUE(leg(c, "a", "d").passed.empty());
  const TransferLeg ac = leg(c, "a", "c");
  EXPECT_NEAR(ac.theta_target, kPi, 1e-12);
  ASSERT_EQ(ac.passed.size(), 1u);
  EXPECT_EQ(ac.passed[0].name, "b");
  const TransferLeg ca = leg(c, "c", "a");
  EXPECT_NEAR(ca.theta_target, 2 * kPi, 1e-12);  // θ is continuous: a half turn positive from π
  ASSERT_EQ(ca.passed.size(), 1u);
  EXPECT_EQ(ca.passed[0].name, "d");
  EXPECT_DOUBLE_EQ(ca.deepest_clearance, 420.0);
}

TEST(TransferLeg, ThetaRangeChoosesTheWayThatStaysInside) {
  Cell c = test_cell();
  c.theta_range = std::array<double, 2>{-0.1, 3.3};
  const TransferLeg ca = leg(c, "c", "a");
  EXPECT_NEAR(ca.theta_target, 0.0, 1e-12);
  ASSERT_EQ(ca.passed.size(), 1u);
  EXPECT_EQ(ca.passed[0].name, "b");
  test::expect_input_error([&] { (void)leg(c, "a", "d"); }, {"theta_range", "'d'"});
}

TEST(TransferLeg, EndsFollowLoadedAndEmptyLegs) {
  const Cell c = test_cell();
  const TransferLeg loaded = leg(c, "a", "b");
  EXPECT_DOUBLE_EQ(loaded.start[Axis::kZ], 5.0);  // lifted at a
  EXPECT_DOUBLE_EQ(loaded.z_clear, 35.0);
  EXPECT_DOUBLE_EQ(loaded.z_final, 30.0);  // placed at b
  const TransferLeg empty = leg(c, "b", "a", false);
  EXPECT_DOUBLE_EQ(empty.start[Axis::kZ], 30.0);  // lowered at b
  EXPECT_DOUBLE_EQ(empty.z_clear, 0.0);
  EXPECT_DOUBLE_EQ(empty.z_final, 5.0);  // lifted under the wafer at a
  test::expect_input_error([&] { (void)leg(c, "a", "a"); }, {"must differ"});
}

// The rules of docs/cell-spec.md checked on the sampled rows alone.
void expect_rules_kept(const Cell& c, const TransferLeg& l, const PathSpec& spec) {
  const Path path(spec);
  bool rotated = false, arrived_inside = false;
  const double sf = c.wafer.safety_factor;
  const double stroke_start = l.has_stroke() ? spec.axes[Axis::kZ].back().start_time : path.duration();
  double last_inside_b = 0.0;
  for_each_move_row(path, c.arm.rate, "rate", [&](const std::array<double, kMoveCsvColumns>& row) {
    if (row[1] <= l.to.clearance) last_inside_b = row[0];
  });
  for_each_move_row(path, c.arm.rate, "rate", [&](const std::array<double, kMoveCsvColumns>& row) {
    const double t = row[0], r = row[1], th = row[2], z = row[3];
    EXPECT_GE(r, c.home_radius - 1e-9) << t;
    rotated = rotated || r <= l.from.clearance + 1e-9;
    if (!rotated) {
      EXPECT_NEAR(th, l.start[Axis::kTheta], 1e-9) << t;
      EXPECT_NEAR(z, l.start[Axis::kZ], 1e-9) << t;
    }
    if (t > last_inside_b && t < stroke_start) {
      EXPECT_NEAR(th, l.theta_target, 1e-9) << t;
      EXPECT_NEAR(z, l.z_clear, 1e-9) << t;
      arrived_inside = true;
    }
    // The slip margin from the columns' own formula (r, θ rates and accelerations, z̈).
    const double a = test::horizontal_acceleration(r, row[4], row[7], row[5], row[8]);
    if (l.loaded && a > 0.0)
      EXPECT_GE(c.wafer.friction_coefficient * (c.wafer.gravity + row[9]) / a, sf * (1 - 1e-6)) << t;
  });
  EXPECT_TRUE(arrived_inside);
  const PolarPoint end = l.end();
  for (const Axis a : kAllAxes) {
    EXPECT_NEAR(path.start()[a], l.start[a], 1e-12);
    EXPECT_NEAR(path.target()[a], end[a], 1e-12);
  }
}

TEST(TransferDesign, KeepsTheRulesSlipAndBeatsTheSequentialTransfer) {
  const Cell c = test_cell();
  const TransferLeg l = leg(c, "a", "c");
  const TransferDesign d = design_transfer(c, l, quick_search());
  expect_rules_kept(c, l, d.designed.path);
  expect_rules_kept(c, l, d.sequential.path);
  EXPECT_TRUE(d.designed.keep_out.ok) << d.designed.keep_out.violation;
  ASSERT_TRUE(d.designed.min_slip_margin);
  EXPECT_GE(*d.designed.min_slip_margin, c.wafer.safety_factor);
  EXPECT_LT(d.designed.transfer_time, 0.85 * d.sequential.transfer_time);
  // θ passes b within its clearance.
  const Path path(d.designed.path);
  const AxisMotion& turn = path.segments(Axis::kTheta).front();
  double t_b = 0.0;
  for (double t = turn.start_time; t < turn.start_time + turn.profile.duration(); t += 1e-4) {
    if (path.axis_at(Axis::kTheta, t).position >= kPi / 2) {
      t_b = t;
      break;
    }
  }
  EXPECT_LE(path.axis_at(Axis::kR, t_b).position, 450.0 + 1e-6);
  // The placement starts on a settled blade: the time to placement adds up.
  EXPECT_NEAR(d.designed.transfer_time,
              d.designed.travel_time + d.designed.settling_time + d.designed.stroke_time, 1e-9);
}

TEST(TransferDesign, StationsAtOneAngleMakeAPureRadialAndVerticalTransfer) {
  Cell c = test_cell();
  c.stations[1].theta = 0.0;  // b above a
  const TransferDesign d = design_transfer(c, leg(c, "a", "b"), quick_search());
  EXPECT_TRUE(d.designed.path.axes[Axis::kTheta].empty());
  const Path path(d.designed.path);
  for (double t = 0.0; t <= path.duration(); t += 1e-3)
    EXPECT_EQ(path.at(t).axes[Axis::kTheta].position, 0.0);
}

TEST(TransferDesign, NothingToOverlapMakesTheSequentialTransfer) {
  Cell c = test_cell();
  for (Station& s : c.stations) {
    s.clearance = c.home_radius;
    s.z = 0.0;
  }
  const TransferDesign d = design_transfer(c, leg(c, "a", "b"), quick_search());
  EXPECT_TRUE(d.designed.keep_out.ok) << d.designed.keep_out.violation;
  // The axes move one at a time, as in the sequential transfer: no segment starts before another ends.
  std::vector<std::pair<double, double>> spans;
  for (const Axis a : kAllAxes) {
    for (const PathSegmentSpec& s : d.designed.path.axes[a])
      spans.emplace_back(s.start_time, s.start_time + s.profile.duration());
  }
  std::sort(spans.begin(), spans.end());
  for (std::size_t i = 1; i < spans.size(); ++i) EXPECT_GE(spans[i].first, spans[i - 1].second - 1e-9) << i;
  EXPECT_NEAR(d.designed.keep_out.min_radius, c.home_radius, 1e-9);
  // So its travel is the sequential one's (each segment alone is already the fastest slip-safe one);
  // what the design may still win is the settling (its segments' jerks), never travel.
  EXPECT_GT(d.designed.travel_time, 0.99 * d.sequential.travel_time);
  EXPECT_LE(d.designed.transfer_time, d.sequential.transfer_time);
}

// A window between the designed transfer's settling and the sequential one's: the sequential
// transfer then rings past it, the design does not.
double window_between(const Cell& c, const TransferLeg& l) {
  const TransferDesign d = design_transfer(c, l, quick_search());
  EXPECT_LT(d.designed.settling_time, 0.5 * d.sequential.settling_time);
  return 0.5 * (d.designed.settling_time + d.sequential.settling_time);
}

TEST(TransferDesign, AReferenceThatDoesNotSettleNeverBlocksTheDesign) {
  Cell c = test_cell();
  const TransferLeg l = leg(c, "a", "c");
  c.arm.settling.window = window_between(c, l);
  const TransferDesign d = design_transfer(c, l, quick_search());
  ASSERT_TRUE(d.sequential.not_settled);
  EXPECT_NE(d.sequential.not_settled->find("sequential transfer a → c"), std::string::npos)
      << *d.sequential.not_settled;
  EXPECT_FALSE(d.sequential.settled_time());
  EXPECT_GT(d.sequential.arm.residual_magnitude, c.arm.settling.band);
  // The design settles inside the window and keeps every rule.
  EXPECT_FALSE(d.designed.not_settled);
  EXPECT_LE(d.designed.settling_time, c.arm.settling.window);
  expect_rules_kept(c, l, d.designed.path);
  EXPECT_TRUE(d.designed.keep_out.ok) << d.designed.keep_out.violation;

  const nlohmann::ordered_json j = transfer_summary_json(d, quick_search());
  EXPECT_TRUE(j["sequential_time"].is_null());
  EXPECT_TRUE(j["sequential"]["transfer_time"].is_null());
  EXPECT_TRUE(j["sequential"]["settling_time"].is_null());
  EXPECT_EQ(j["sequential"]["not_settled"], *d.sequential.not_settled);
  EXPECT_DOUBLE_EQ(j["sequential"]["residual_peak"].get<double>(), d.sequential.arm.residual_magnitude);
  EXPECT_EQ(j["saving_basis"], "sequential_travel_time");
  EXPECT_NEAR(j["saving_percent"].get<double>(),
              100.0 * (1.0 - d.designed.transfer_time / d.sequential.travel_time), 1e-9);
  EXPECT_DOUBLE_EQ(j["transfer_time"].get<double>(), d.designed.transfer_time);
}

TEST(TransferDesign, ASettledReferenceIsTheSavingsBasis) {
  const Cell c = test_cell();
  const TransferDesign d = design_transfer(c, leg(c, "a", "b"), quick_search());
  const nlohmann::ordered_json j = transfer_summary_json(d, quick_search());
  EXPECT_EQ(j["saving_basis"], "sequential_time");
  EXPECT_FALSE(j["sequential"].contains("not_settled"));
  EXPECT_NEAR(j["saving_percent"].get<double>(),
              100.0 * (1.0 - d.designed.transfer_time / d.sequential.transfer_time), 1e-9);
}

TEST(TransferDesign, AnArmThatSettlesAfterNeitherTransferIsAnInputError) {
  Cell c = test_cell();
  c.arm.settling.window = 1e-3;
  test::expect_input_error([&] { (void)design_transfer(c, leg(c, "a", "c"), quick_search()); },
                           {"robot.settling.window", "designed transfer a → c", "nor after the sequential"});
}

TEST(KeepOut, FindsATurnBeforeTheBladeIsClear) {
  const Cell c = test_cell();
  const TransferLeg l = leg(c, "a", "b");
  const TransferDesign d = design_transfer(c, l, quick_search());
  PathSpec early = d.designed.path;
  early.axes[Axis::kTheta].front().start_time = 0.0;  // θ turns while the blade is still in a
  const KeepOutCheck k = check_keep_out(Path(early), l, c);
  EXPECT_FALSE(k.ok);
  EXPECT_NE(k.violation.find("clearance of a"), std::string::npos) << k.violation;
}

}  // namespace
}  // namespace takt
