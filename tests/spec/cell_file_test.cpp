#include "takt/spec/cell_file.hpp"

#include <gtest/gtest.h>

#include "support/input_error.hpp"
#include "support/test_cell.hpp"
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

}  // namespace
}  // namespace takt
