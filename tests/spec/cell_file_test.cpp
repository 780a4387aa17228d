#include "takt/spec/cell_file.hpp"

#include <gtest/gtest.h>

#include "support/input_error.hpp"
#include "support/test_cell.hpp"
#include "takt/cell/swap_design.hpp"
#include "takt/cell/transfer_design.hpp"
#include "takt/spec/path_file.hpp"

namespace takt {
namespace {

TEST(CellFile, TheBuiltInCellIsTheExample) {
  const Cell c = default_cell();
  EXPECT_EQ(c.stations.size(), 4u);
  EXPECT_EQ(c.stations[2].name, "chamber");
  EXPECT_DOUBLE_EQ(c.home_radius, 250.0);
  ASSERT_EQ(c.arm.modes.size(), 2u);
  EXPECT_EQ(c.arm.modes[0].direction, Direction::kVertical);
  EXPECT_EQ(c.arm.modes[0].driven_by, Direction::kRadial);
  EXPECT_EQ(c.arm.modes[1].driven_by, Direction::kTangential);  // its direction, by default
  EXPECT_DOUBLE_EQ(c.arm.modes[0].frequency.at(660.0), 12.1);
  EXPECT_DOUBLE_EQ(c.limits[Axis::kR].deceleration, 3000.0);  // the acceleration, by default
}

TEST(CellFile, WritesWhatReadsBackTheSame) {
  Cell c = test::test_cell();
  c.theta_range = std::array<double, 2>{-0.25, 4.5};
  c.arm.modes.push_back(
      {Direction::kTangential, Direction::kRadial, FrequencyCurve{{{0.0, 30.1}}}, 0.1, 0.0002});
  c.stations[1].name = "load \"lock\"";
  const std::string text = format_cell_spec(c, "written");
  const Cell back = parse_cell_spec(text, "written.toml");
  EXPECT_EQ(format_cell_spec(back, "written"), text);
  EXPECT_EQ(back.stations[1].name, c.stations[1].name);
  EXPECT_EQ(back.arm.modes[1].frequency.points, c.arm.modes[1].frequency.points);
  EXPECT_EQ(back.theta_range, c.theta_range);
}

TEST(CellFile, ModeKeysAreChecked) {
  const std::string base(default_cell_text());
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  test::expect_input_error([&] { (void)parse_cell_spec(with("damping = 0.02", "damping = 1.5"), "c.toml"); },
                           {"c.toml", "robot.mode[0].damping"});
  test::expect_input_error(
      [&] { (void)parse_cell_spec(with("driven_by = \"radial\"", "driven_by = \"sideways\""), "c.toml"); },
      {"c.toml", "robot.mode[0].driven_by"});
}

TEST(PathFile, ADesignedTransferReadsBackAsTheSamePath) {
  const Cell c = test::test_cell();
  const TransferLeg leg = plan_leg(c, c.stations[0], c.stations[2], true, std::nullopt, "to");
  const TransferDesign d = design_transfer(c, leg, test::quick_search());
  const Path made(d.designed.path);
  const Path back = make_path(parse_path_spec(format_path_spec(d.designed.path), "t.toml"), "t.toml");
  ASSERT_EQ(back.duration(), made.duration());
  for (double t = 0.0; t <= made.duration(); t += 1e-3) {
    const MoveState a = made.at(t), b = back.at(t);
    for (const Axis x : kAllAxes) {
      ASSERT_EQ(a.axes[x].position, b.axes[x].position) << t;
      ASSERT_EQ(a.axes[x].acceleration, b.axes[x].acceleration) << t;
    }
  }
}

TEST(PathFile, ADesignedSwapReadsBackAsBothBladesPathsAndWhenTheyCarry) {
  Cell c = test::test_cell();
  c.blades = {{"A", 0.0, 0.0}, {"B", 0.0, 12.0}};
  const SwapDesign d = design_swap(c, plan_swap(c, "c", "--station"), test::schedule_search());
  const BladeSpans carried = carried_spans(d.designed);
  const std::string text = format_blade_path_spec(d.designed.path, carried, "swap");
  ASSERT_TRUE(is_blade_path_text(text));
  EXPECT_FALSE(is_blade_path_text(format_path_spec(d.designed.path.a)));
  const BladePathSpec back = parse_blade_path_spec(text, "s.toml");
  EXPECT_EQ(back.carried, carried);
  for (const auto& [made, read] :
       {std::pair{&d.designed.path.a, &back.paths.a}, {&d.designed.path.b, &back.paths.b}}) {
    const Path m(*made), r(*read);
    ASSERT_EQ(m.duration(), r.duration());
    for (double t = 0.0; t <= m.duration(); t += 1e-3) {
      for (const Axis x : kAllAxes) ASSERT_EQ(m.axis_at(x, t).position, r.axis_at(x, t).position) << t;
    }
  }
  // Single-blade readers name what they are given; the dual-blade reader names its own keys.
  test::expect_input_error([&] { (void)parse_path_spec(text, "s.toml"); },
                           {"s.toml", "start.r_A", "dual-blade"});
  // Every occurrence of `from` in the written file replaced.
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    for (std::size_t at = t.find(from); at != std::string::npos; at = t.find(from, at + to.size()))
      t.replace(at, from.size(), to);
    return t;
  };
  test::expect_input_error([&] { (void)parse_blade_path_spec(with("axis.r_B.", "axis.r."), "s.toml"); },
                           {"s.toml", "axis.r", "dual-blade"});
  test::expect_input_error(
      [&] { (void)parse_blade_path_spec(with("[carried]\nA = [[", "[carried]\nA = [[-1, 0], ["), "s.toml"); },
      {"s.toml", "carried.A", "in order"});
  // Without [carried] each blade carries throughout.
  const BladePathSpec all = parse_blade_path_spec(text.substr(0, text.find("[carried]")), "s.toml");
  const double end = std::max(Path(all.paths.a).duration(), Path(all.paths.b).duration());
  EXPECT_EQ(all.carried, (BladeSpans{{{{0.0, end}}, {{0.0, end}}}}));
}

}  // namespace
}  // namespace takt
