#include "takt/profile/bezier_profile.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "support/tolerances.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

using test::kRoundoff;
using test::kTableRounding;
constexpr double kQuarterTurn = std::numbers::pi / 2;  // the paper's 90° rotation [rad]

TEST(BezierProfile, ReproducesTable5TravelTimes) {
  EXPECT_NEAR(BezierProfile(kQuarterTurn, 1.0436, {3, 0.8207, {0.4090}}).duration(), 2.3259, kTableRounding);
  EXPECT_NEAR(BezierProfile(680.0, 647.8219, {3, 1.0469, {0.4032}}).duration(), 2.0966, kTableRounding);
  EXPECT_NEAR(BezierProfile(kQuarterTurn, 1.0472, {5, 0.42, {0.16, 0.24, 0.44}}).duration(), 1.9200,
              kTableRounding);
  EXPECT_NEAR(BezierProfile(680.0, 748.9721, {5, 0.4554, {0.16, 0.24, 0.44}}).duration(), 1.3633,
              kTableRounding);
}

TEST(BezierProfile, Table9AsymmetricTravelTimeIsExact) {
  // T = (x1_acc + x1_dec)/2 + S/x2; the paper prints 1.5291 s, 1 ms short of its own parameters.
  const BezierProfile p(680.0, 748.9721, {5, 0.4554, {0.16, 0.24, 0.44}}, RampShape{3, 0.7890, {0.3972}});
  EXPECT_NEAR(p.duration(), 1.53011, 5e-6);
  EXPECT_NEAR(p.duration(), (0.4554 + 0.7890) / 2 + 680.0 / 748.9721, kRoundoff);
  EXPECT_FALSE(p.symmetric());
}

TEST(BezierProfile, RejectsRampsThatOverrunTheDistance) {
  try {
    BezierProfile p(100.0, 500.0, {3, 0.5, {0.4}});
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("overrun the distance"));
  }
  EXPECT_THROW(BezierProfile(-1.0, 500.0, {3, 0.5, {0.4}}), InputError);
}

TEST(BezierProfile, ZeroCruiseMoveIsAccepted) {
  // x1·x2 = S exactly: the ramps meet at the cruise velocity.
  const BezierProfile p(1.0, 2.0, {3, 0.5, {0.4}});
  EXPECT_NEAR(p.cruise_time(), 0.0, kRoundoff);
  EXPECT_NEAR(p.duration(), 1.0, kRoundoff);
}

TEST(BezierProfile, StateIsContinuousAcrossPhaseBoundaries) {
  const BezierProfile p(680.0, 748.9721, {5, 0.4554, {0.16, 0.24, 0.44}}, RampShape{3, 0.7890, {0.3972}});
  constexpr double kDelta = 1e-9;
  for (const double t : {p.accel().time(), p.accel().time() + p.cruise_time()}) {
    const State before = p.at(t - kDelta);
    const State after = p.at(t + kDelta);
    EXPECT_NEAR(before.position, after.position, 2 * kDelta * 750.0 + kRoundoff * 680.0);
    EXPECT_NEAR(before.velocity, after.velocity, 1e-5);
    EXPECT_NEAR(before.acceleration, after.acceleration, 1e-3);
  }
  // Near the end the decel formula itself closes the distance.
  EXPECT_NEAR(p.at(p.duration() - kDelta).position, 680.0, test::kDistanceClosure * 680.0);
}

TEST(BezierProfile, WarmStartedSamplingEqualsRandomAccess) {
  const BezierProfile p(680.0, 748.9721, {5, 0.4554, {0.16, 0.24, 0.44}}, RampShape{3, 0.7890, {0.3972}});
  BezierProfile::Hint hint;
  for (int k = 0; k <= 15301; ++k) {
    const double t = k * 1e-4;
    const State warm = p.at(t, hint);
    const State cold = p.at(t);
    ASSERT_NEAR(warm.position, cold.position, kRoundoff * 680.0) << "t = " << t;
    ASSERT_NEAR(warm.velocity, cold.velocity, kRoundoff * 750.0) << "t = " << t;
    ASSERT_NEAR(warm.acceleration, cold.acceleration, 1e-9 * 2000.0) << "t = " << t;
  }
}

}  // namespace
}  // namespace takt
