#include "takt/profile/valid_ranges.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/input_error.hpp"
#include "takt/profile/bezier_profile.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

using ::testing::HasSubstr;

TEST(ValidRanges, EdgesAreInsideAndTheNextNumberOutIsAnError) {
  for (const ValidRange& r :
       {kDistanceRange, kVelocityRange, kRampTimeRange, kAccelerationRange, kJerkRange}) {
    EXPECT_NO_THROW(require_in_range("x", r.lo, r));
    EXPECT_NO_THROW(require_in_range("x", r.hi, r));
    EXPECT_THAT(test::input_error_of([&] { require_in_range("x", std::nextafter(r.hi, INFINITY), r); }),
                HasSubstr("x must be a finite number in ["));
    EXPECT_FALSE(test::input_error_of([&] { require_in_range("x", std::nextafter(r.lo, 0.0), r); }).empty());
    EXPECT_FALSE(test::input_error_of([&] { require_in_range("x", NAN, r); }).empty());
  }
  EXPECT_THAT(test::input_error_of([] { require_in_range("travel time", 0.0, kTravelTimeRange); }),
              HasSubstr("travel time must be a finite number in (0, 1e+06] s"));
}

TEST(ValidRanges, ProfilesRefuseInputOutsideTheEnvelope) {
  const RampShape cubic{3, 0.5, {0.4}};
  EXPECT_NO_THROW(BezierProfile(1e6, 1e6, cubic));
  EXPECT_THAT(test::input_error_of([&] { (void)BezierProfile(2e6, 1e3, cubic); }), HasSubstr("distance"));
  EXPECT_THAT(test::input_error_of([&] {
                (void)BezierProfile(1.0, 1.0, RampShape{3, 5e-5, {0.4}});
              }),
              HasSubstr("accel.time"));
  // 1 mm at 1e-6 mm/s would take 10^6 s of cruise: past the travel-time range.
  EXPECT_THAT(test::input_error_of([&] {
                (void)BezierProfile(2.0, 1e-6, RampShape{3, 1.0, {0.4}});
              }),
              HasSubstr("travel time"));
  EXPECT_THAT(
      test::input_error_of([] {
        (void)time_optimal_profile(
            10.0,
            {.velocity = 100, .acceleration = 2e9, .deceleration = 1e3, .jerk = 1e4, .decel_jerk = 1e4});
      }),
      HasSubstr("limits.acceleration"));
}

}  // namespace
}  // namespace takt
