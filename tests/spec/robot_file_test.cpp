#include "takt/spec/robot_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace takt {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(RobotFile, AModeDrivenByMotorTorqueRoundTrips) {
  RobotModel robot = default_robot();
  robot.modes = {ArmMode{.frequency = 9.5, .damping = 0.03, .gain = 0.004, .inertia_ratio = 1.0 / 3.0},
                 ArmMode{.frequency = 31.0, .damping = 0.05, .gain = 0.001}};
  const std::string text = format_robot_spec(robot);
  const RobotModel back = parse_robot_spec(text, "robot.toml");
  ASSERT_EQ(back.modes.size(), 2u);
  EXPECT_EQ(back.modes[0].inertia_ratio, 1.0 / 3.0);
  EXPECT_EQ(back.modes[1].inertia_ratio, 0.0);
  EXPECT_EQ(format_robot_spec(back), text);
}

TEST(RobotFile, AStiffTransmissionWritesNoInertiaRatio) {
  EXPECT_THAT(format_robot_spec(default_robot()), Not(HasSubstr("inertia_ratio")));
  const RobotModel read =
      parse_robot_spec("[[mode]]\nfrequency = 12\ndamping = 0.02\ngain = 0.004\n", "r.toml");
  EXPECT_EQ(read.modes[0].inertia_ratio, 0.0);
}

}  // namespace
}  // namespace takt
