#include "takt/physics/slip.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "takt/error.hpp"

namespace takt {
namespace {

constexpr double kTolerance = 1e-9;

TEST(Slip, FrictionLimitIsMuTimesGOverSafetyFactor) {
  const SlipLimits l = friction_slip_limits(0.21, 1.2);
  EXPECT_NEAR(l.acceleration, 0.21 * 9806.65 / 1.2, kTolerance);
  EXPECT_EQ(l.acceleration, l.deceleration);
}

TEST(Slip, FlatEndEffectorWithoutDragIsPlainCoulomb) {
  const SlipLimits l = tilt_slip_limits({.friction_coefficient = 0.3, .mass = 0.128});
  EXPECT_NEAR(l.acceleration, 0.3 * 9806.65, kTolerance);
  EXPECT_NEAR(l.deceleration, 0.3 * 9806.65, kTolerance);
}

TEST(Slip, Table8TiltsLowerTheDecelThresholdByAboutTwentyMmPerS2) {
  // docs/method.md §2: the gap is ≈ g·(θ1 + θ2)·(1 + μ²) with the tilts in radians.
  const double mu = 0.21;
  const SlipLimits l = tilt_slip_limits(
      {.friction_coefficient = mu, .mass = 0.128, .tilt_accel_deg = 0.03711, .tilt_decel_deg = 0.07433});
  const double theta = (0.03711 + 0.07433) * M_PI / 180.0;
  const double gap = 9806.65 * theta * (1 + mu * mu);
  EXPECT_NEAR(l.acceleration - l.deceleration, gap, 0.01 * gap);
  EXPECT_NEAR(l.acceleration - l.deceleration, 20.0, 1.0);
  // Small-angle check of Eq 12 itself: a_s1 ≈ g·(μ + θ1·(1 + μ²)).
  EXPECT_NEAR(l.acceleration, 9806.65 * (mu + 0.03711 * M_PI / 180.0 * (1 + mu * mu)), 0.01);
}

TEST(Slip, DragHelpsAcceleratingAndHurtsDecelerating) {
  const SlipLimits still = tilt_slip_limits({.friction_coefficient = 0.2, .mass = 0.128});
  const SlipLimits windy = tilt_slip_limits({.friction_coefficient = 0.2, .mass = 0.128, .drag = 0.001});
  EXPECT_NEAR(windy.acceleration - still.acceleration, 0.001 / 0.128 * 1000.0, kTolerance);
  EXPECT_NEAR(still.deceleration - windy.deceleration, 0.001 / 0.128 * 1000.0, kTolerance);
}

TEST(Slip, RejectsNonsense) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  EXPECT_THAT([] { (void)friction_slip_limits(-0.1, 1.2); },
              ThrowsMessage<InputError>(HasSubstr("slip.friction_coefficient")));
  EXPECT_THAT([] { (void)friction_slip_limits(0.2, 0.5); },
              ThrowsMessage<InputError>(HasSubstr("slip.safety_factor")));
  EXPECT_THAT([] { (void)tilt_slip_limits({.friction_coefficient = 0.2, .mass = 0.0}); },
              ThrowsMessage<InputError>(HasSubstr("slip.wafer_mass")));
  EXPECT_THAT([] { (void)tilt_slip_limits({.friction_coefficient = 0.2, .mass = 1, .tilt_decel_deg = 45}); },
              ThrowsMessage<InputError>(HasSubstr("slip.tilt_decel_deg")));
  EXPECT_THAT([] { (void)tilt_slip_limits({.friction_coefficient = 0.01, .mass = 0.128, .drag = 0.1}); },
              ThrowsMessage<InputError>(HasSubstr("slides while decelerating")));
}

}  // namespace
}  // namespace takt
