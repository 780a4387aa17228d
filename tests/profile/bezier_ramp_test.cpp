#include "takt/profile/bezier_ramp.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/bezier_reference.hpp"
#include "support/input_error.hpp"
#include "support/tolerances.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

using test::kRoundoff;
using ::testing::HasSubstr;

std::string error_of(const RampShape& shape, double velocity = 1.0) {
  return test::input_error_of([&] { BezierRamp ramp(shape, velocity, "accel"); });
}

TEST(BezierRamp, RejectsEvenTooLowAndTooHighDegrees) {
  EXPECT_THAT(error_of({2, 1.0, {}}), HasSubstr("accel.degree"));
  EXPECT_THAT(error_of({4, 1.0, {0.2, 0.3}}), HasSubstr("accel.degree"));
  EXPECT_THAT(error_of({17, 1.0, std::vector<double>(15, 0.2)}), HasSubstr("accel.degree"));
}

TEST(BezierRamp, RejectsWrongRatioCountAndRatiosOutOfRange) {
  EXPECT_THAT(error_of({5, 1.0, {0.2}}), HasSubstr("accel.ratios must hold 3 numbers"));
  EXPECT_THAT(error_of({3, 1.0, {1.0}}), HasSubstr("accel.ratios[0]"));
  EXPECT_THAT(error_of({3, 1.0, {0.0}}), HasSubstr("accel.ratios[0]"));
  EXPECT_THAT(error_of({5, 1.0, {0.2, 0.3, 1.5}}), HasSubstr("accel.ratios[2]"));
  EXPECT_THAT(error_of({3, -1.0, {0.4}}), HasSubstr("accel.time"));
  EXPECT_THAT(error_of({3, 1.0, {0.4}}, std::nan("")), HasSubstr("velocity"));
}

TEST(BezierRamp, RejectsARampWhoseTimeRunsBackwards) {
  // P₂.x = 0.9·x1 but its mirror P₃.x = 0.1·x1: t(u) turns back mid-ramp.
  EXPECT_THAT(error_of({5, 1.0, {0.5, 0.9, 0.5}}), HasSubstr("time run backwards"));
}

TEST(BezierRamp, AreaIsHalfOfBoxWhenPointSymmetric) {
  for (const RampShape& shape : {RampShape{3, 0.8, {0.41}}, RampShape{5, 0.45, {0.16, 0.24, 0.44}},
                                 RampShape{7, 1.3, {0.1, 0.2, 0.1, 0.35, 0.6}}}) {
    const BezierRamp ramp(shape, 650.0, "accel");
    const State end = ramp.state_at_parameter(1.0);
    EXPECT_NEAR(end.position, 0.5 * shape.time * 650.0, kRoundoff * 650.0) << "degree " << shape.degree;
    EXPECT_NEAR(end.velocity, 650.0, kRoundoff * 650.0);
    EXPECT_NEAR(end.acceleration, 0.0, kRoundoff * 650.0);
    const State start = ramp.state_at_parameter(0.0);
    EXPECT_EQ(start.velocity, 0.0);
    EXPECT_EQ(start.acceleration, 0.0);
  }
}

TEST(BezierRamp, CubicMatchesClosedForms) {
  // docs/method.md §1: a(u) = 2·x2·w / (x1·(c + (2 − 6c)·w)), j(u) = 16·x2·c·s / (3·x1²·[(1 − c) − (1 −
  // 3c)·s²]³).
  const double x1 = 1.0469, x2 = 647.8219, c = 0.4032;
  const BezierRamp ramp({3, x1, {c}}, x2, "accel");
  for (double u = 0.0; u <= 1.0; u += 0.05) {
    const double w = u * (1 - u), s = 1 - 2 * u;
    const double a = 2 * x2 * w / (x1 * (c + (2 - 6 * c) * w));
    const double q = (1 - c) - (1 - 3 * c) * s * s;
    const double j = 16 * x2 * c * s / (3 * x1 * x1 * q * q * q);
    const State state = ramp.state_at_parameter(u);
    EXPECT_NEAR(state.acceleration, a, kRoundoff * 1e3 * x2) << "u = " << u;
    EXPECT_NEAR(state.jerk, j, kRoundoff * 1e4 * x2) << "u = " << u;
  }
}

TEST(BezierRamp, AgreesWithDeCasteljauOnHighDegrees) {
  const std::vector<double> ratios = {0.08, 0.2, 0.1, 0.33, 0.45, 0.41, 0.3};
  const BezierRamp ramp({9, 0.7, ratios}, 2.0, "decel");
  const auto reference = test::reference_ramp(0.7, 2.0, ratios);
  for (double u = 0.0; u <= 1.0; u += 1.0 / 32) {
    const test::ReferencePoint p = test::reference_point(reference, u);
    const State s = ramp.state_at_parameter(u);
    EXPECT_NEAR(ramp.time_at(u), p.time, kRoundoff);
    EXPECT_NEAR(s.velocity, p.velocity, kRoundoff * 10);
    EXPECT_NEAR(s.acceleration, p.acceleration, 1e-9 * std::abs(p.acceleration) + 1e-9);
    EXPECT_NEAR(s.jerk, p.jerk, 1e-9 * std::abs(p.jerk) + 1e-8);
  }
}

TEST(BezierRamp, ParameterInvertsTimeToRounding) {
  const BezierRamp ramp({5, 0.4554, {0.16, 0.24, 0.44}}, 748.9721, "accel");
  for (int k = 0; k <= 1000; ++k) {
    const double tau = 0.4554 * k / 1000.0;
    const double u = ramp.parameter_at(tau);
    EXPECT_NEAR(ramp.time_at(u), tau, 4e-16) << "tau = " << tau;
    const double warm = ramp.parameter_at(tau, std::min(1.0, u + 1e-3));
    EXPECT_NEAR(warm, u, 1e-14);
  }
  EXPECT_EQ(ramp.parameter_at(-1.0), 0.0);
  EXPECT_EQ(ramp.parameter_at(1.0), 1.0);
}

// The one-pass evaluation (table start + one Newton step by Taylor terms), the cursor path and the
// bracketed Newton fallback all agree with solving first and evaluating after, for every degree and
// for cursor jumps far beyond any prediction.
TEST(BezierRamp, EveryEvaluationPathAgreesWithSolveThenEvaluate) {
  const std::vector<RampShape> shapes = {{3, 0.789, {0.3972}},
                                         {5, 0.4554, {0.16, 0.24, 0.44}},
                                         {7, 0.9, {0.1, 0.2, 0.05, 0.3, 0.5}},
                                         {9, 0.3, {0.05, 0.1, 0.0, 0.2, 0.3, 0.3, 0.6}},
                                         {15, 2.0, std::vector<double>(13, 0.3)}};
  for (const RampShape& shape : shapes) {
    const BezierRamp ramp(shape, 700.0, "accel");
    const BezierRamp untabulated(shape, 700.0, "accel", BezierRamp::TimeTable::kSkip);
    detail::RampCursor cursor;
    const double scale_a = std::max(1.0, 700.0 / shape.time * 10);
    for (int k = 0; k <= 2000; ++k) {
      // In order, then every fifth point a jump back or ahead across the ramp.
      const double tau = k % 5 == 4 ? shape.time * std::fmod(k * 0.618, 1.0) : shape.time * k / 2000.0;
      const State exact = ramp.state_at_parameter(ramp.parameter_at(tau));
      for (const State& s :
           {ramp.state_at_time(tau), ramp.state_at_time(tau, cursor), untabulated.state_at_time(tau)}) {
        ASSERT_NEAR(s.position, exact.position, 1e-12 * 700.0 * shape.time) << "degree " << shape.degree;
        ASSERT_NEAR(s.velocity, exact.velocity, 1e-12 * 700.0) << "degree " << shape.degree;
        ASSERT_NEAR(s.acceleration, exact.acceleration, 1e-10 * scale_a) << "degree " << shape.degree;
        ASSERT_NEAR(s.jerk, exact.jerk, 1e-9 * scale_a / shape.time + 1e-9 * std::abs(exact.jerk))
            << "degree " << shape.degree;
      }
    }
  }
}

}  // namespace
}  // namespace takt
