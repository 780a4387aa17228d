#include "takt/sim/robot_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"

namespace takt {
namespace {

using ::testing::HasSubstr;

std::string error_of(const RobotModel& robot) {
  return test::input_error_of([&] { robot.validate(); });
}

TEST(RobotModel, TheBuiltInRobotIsThePapersArm) {
  const RobotModel r = default_robot();
  EXPECT_NO_THROW(r.validate());
  ASSERT_FALSE(r.modes.empty());
  EXPECT_EQ(r.modes.front().frequency, 12.1);  // the strongest mode of the modal test (docs/method.md §5)
  EXPECT_EQ(r.settling.band, 0.05);            // ±50 µm
  EXPECT_EQ(r.settling.window, 0.5);
  EXPECT_EQ(r.settling.repeats, 10);
  ASSERT_TRUE(r.wafer.has_value());
  EXPECT_EQ(r.wafer->tilt_accel_deg, kPaperWafer.tilt_accel_deg);  // Table 8
  EXPECT_EQ(r.wafer->tilt_decel_deg, kPaperWafer.tilt_decel_deg);
  EXPECT_EQ(r.wafer->mass, 0.128);
}

TEST(RobotModel, ValidateNamesTheFirstFieldOutOfRange) {
  RobotModel r = default_robot();
  r.rate = 0.0;
  EXPECT_THAT(error_of(r), HasSubstr("rate must be a finite number in (0, 1e6] Hz (got 0)"));
  r = default_robot();
  r.modes.front().frequency = r.rate;  // above Nyquist
  EXPECT_THAT(error_of(r), HasSubstr("mode[0].frequency"));
  r = default_robot();
  r.modes.push_back({.frequency = 30.0, .damping = 1.0});
  EXPECT_THAT(error_of(r), HasSubstr("mode[1].damping must be within [0, 1)"));
  r = default_robot();
  r.modes.clear();
  EXPECT_THAT(error_of(r), HasSubstr("at least one [[mode]]"));
  r = default_robot();
  r.settling.window = 61.0;
  EXPECT_THAT(error_of(r), HasSubstr("settling.window"));
  r = default_robot();
  r.servo.velocity_feedforward = 1.5;
  EXPECT_THAT(error_of(r), HasSubstr("servo.velocity_feedforward"));
}

TEST(RobotModel, AnIdealServoNeedsNoLoopGains) {
  RobotModel r = default_robot();
  r.servo.kind = ServoModel::Kind::kIdeal;
  r.servo.position_gain = -1.0;  // unused by an ideal servo
  EXPECT_NO_THROW(r.validate());
}

TEST(RobotModel, ServoKindsHaveTheirFileWords) {
  EXPECT_EQ(name_of(kServoKinds, ServoModel::Kind::kIdeal), "ideal");
  EXPECT_EQ(value_of(kServoKinds, "p"), ServoModel::Kind::kProportional);
}

}  // namespace
}  // namespace takt
