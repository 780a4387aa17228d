#include "takt/profile/compiled_ramp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "support/bezier_reference.hpp"
#include "support/random_cases.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

// The dense comparison: random times per degree (TAKT_RANDOM_CASES of them, 10⁶ in CI's random
// stage), over this many random ramps.
constexpr int kRampsPerDegree = 16;

struct Errors {
  double position = 0.0, velocity = 0.0, acceleration = 0.0, jerk = 0.0;
};

// Largest |compiled − exact| at `points` random times, the exact state from an independent long
// double evaluation of the ramp (de Casteljau on its control values, Newton for the parameter).
Errors measured_errors(const BezierRamp& ramp, const CompiledRamp& compiled, int points,
                       std::mt19937_64& rng) {
  const auto ratios = ramp.ratios();
  const test::PreciseRamp precise(
      test::reference_ramp(ramp.time(), ramp.velocity(), std::vector<double>(ratios.begin(), ratios.end())));
  std::uniform_real_distribution<double> time(0.0, ramp.time());
  Errors e;
  auto worst = [](double& w, double value, long double exact) {
    w = std::max(w, double(std::abs((long double)value - exact)));
  };
  for (int i = 0; i < points; ++i) {
    const double tau = time(rng);
    const test::PreciseRamp::State exact = precise.at_time(tau, ramp.parameter_at(tau));
    const State c = compiled.at(tau);
    worst(e.position, c.position, exact.position);
    worst(e.velocity, c.velocity, exact.velocity);
    worst(e.acceleration, c.acceleration, exact.acceleration);
    worst(e.jerk, c.jerk, exact.jerk);
  }
  return e;
}

// A random valid ramp of the degree: time ratios in [0.05, 0.6], velocity ratios in [0, 1].
std::optional<BezierRamp> random_ramp(int degree, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> time_ratio(0.05, 0.6), velocity_ratio(0.0, 1.0);
  std::uniform_real_distribution<double> ramp_time(0.05, 2.0), velocity(10.0, 2000.0);
  RampShape shape{degree, ramp_time(rng), std::vector<double>(size_t(degree - 2))};
  for (size_t i = 0; i < shape.ratios.size(); ++i) {
    shape.ratios[i] = (i == 0 || i % 2 == 1) ? time_ratio(rng) : velocity_ratio(rng);
  }
  try {
    return BezierRamp(shape, velocity(rng), "accel");
  } catch (const InputError&) {
    return std::nullopt;
  }
}

TEST(CompiledRamp, CertifiedBoundHoldsOnRandomPointsOfEveryDegree) {
  const int points_per_ramp = std::max(1, test::random_cases() / kRampsPerDegree);
  std::mt19937_64 rng(2157);
  for (int degree = BezierRamp::kMinDegree; degree <= BezierRamp::kMaxDegree; degree += 2) {
    int compiled_ramps = 0;
    for (int r = 0; r < kRampsPerDegree;) {
      const std::optional<BezierRamp> ramp = random_ramp(degree, rng);
      if (!ramp) continue;
      ++r;
      const std::optional<CompiledRamp> compiled = CompiledRamp::compile(*ramp);
      if (!compiled) continue;
      ++compiled_ramps;
      const Errors e = measured_errors(*ramp, *compiled, points_per_ramp, rng);
      const RampErrorBound& bound = compiled->bound();
      const RampErrorBound& tolerance = compiled->tolerance();
      SCOPED_TRACE("degree " + std::to_string(degree) + ", ramp " + std::to_string(r) + ", " +
                   std::to_string(compiled->piece_count()) + " pieces");
      EXPECT_LE(e.position, bound.position);
      EXPECT_LE(e.velocity, bound.velocity);
      EXPECT_LE(e.acceleration, bound.acceleration);
      EXPECT_LE(e.jerk, bound.jerk);
      EXPECT_LE(bound.position, tolerance.position);
      EXPECT_LE(bound.velocity, tolerance.velocity);
      EXPECT_LE(bound.acceleration, tolerance.acceleration);
      EXPECT_LE(bound.jerk, tolerance.jerk);
    }
    // Most random ramps compile; the rest (nearly singular t′) keep the exact solver.
    EXPECT_GE(compiled_ramps, kRampsPerDegree / 2) << "degree " << degree;
  }
}

// In-order evaluation keeps a cursor on the current piece; it must land on a piece that covers the
// time, whichever way the times run and right at the pieces' starts, where a stale cursor would
// extrapolate a neighbour.
TEST(CompiledRamp, ACursorWalkInEitherDirectionMeetsTheBound) {
  std::mt19937_64 rng(11);
  for (const int degree : {3, 5, 9, 15}) {
    std::optional<BezierRamp> ramp;
    std::optional<CompiledRamp> compiled;
    while (!compiled) {
      ramp = random_ramp(degree, rng);
      if (ramp) compiled = CompiledRamp::compile(*ramp);
    }
    const auto ratios = ramp->ratios();
    const test::PreciseRamp precise(test::reference_ramp(ramp->time(), ramp->velocity(),
                                                         std::vector<double>(ratios.begin(), ratios.end())));
    std::vector<double> times;
    constexpr int kSteps = 20000;
    for (int k = 1; k <= kSteps; ++k) times.push_back(ramp->time() * k / kSteps);
    for (const double start : compiled->piece_starts()) {
      if (start == 0.0) continue;
      times.insert(times.end(), {std::nextafter(start, 0.0), start, std::nextafter(start, 1e9)});
    }
    std::sort(times.begin(), times.end());
    const RampErrorBound& b = compiled->bound();
    SCOPED_TRACE("degree " + std::to_string(degree) + ", " + std::to_string(compiled->piece_count()) +
                 " pieces");
    for (const bool backwards : {false, true}) {
      if (backwards) std::reverse(times.begin(), times.end());
      CompiledRamp::Cursor cursor;
      for (const double tau : times) {
        const State c = compiled->at_inside(tau, cursor);
        const test::PreciseRamp::State exact = precise.at_time(tau, ramp->parameter_at(tau));
        ASSERT_LE(std::abs((long double)c.position - exact.position), b.position) << "tau = " << tau;
        ASSERT_LE(std::abs((long double)c.velocity - exact.velocity), b.velocity) << "tau = " << tau;
        ASSERT_LE(std::abs((long double)c.acceleration - exact.acceleration), b.acceleration)
            << "tau = " << tau;
        ASSERT_LE(std::abs((long double)c.jerk - exact.jerk), b.jerk) << "tau = " << tau;
      }
    }
  }
}

TEST(CompiledRamp, TolerancesAreTheStatedSharesOfTheRampsPeaks) {
  const double x1 = 0.4554, x2 = 748.9721;
  const std::vector<double> ratios{0.16, 0.24, 0.44};
  const BezierRamp ramp({5, x1, ratios}, x2, "accel");
  const std::optional<CompiledRamp> compiled = CompiledRamp::compile(ramp);
  ASSERT_TRUE(compiled);
  // The peaks from a dense independent evaluation; the compile's are sampled, so at most these.
  const test::ReferenceRamp reference = test::reference_ramp(x1, x2, ratios);
  double peak_acceleration = 0.0, peak_jerk = 0.0;
  for (int i = 0; i <= 100000; ++i) {
    const test::ReferencePoint p = test::reference_point(reference, i / 100000.0);
    peak_acceleration = std::max(peak_acceleration, std::abs(p.acceleration));
    peak_jerk = std::max(peak_jerk, std::abs(p.jerk));
  }
  const RampErrorBound& t = compiled->tolerance();
  EXPECT_DOUBLE_EQ(t.position, 1e-13 * x1 * x2 / 2.0);
  EXPECT_DOUBLE_EQ(t.velocity, 1e-11 * x2);
  EXPECT_LE(t.acceleration, 1e-10 * peak_acceleration * (1.0 + 1e-12));
  EXPECT_GE(t.acceleration, 0.99 * 1e-10 * peak_acceleration);
  EXPECT_LE(t.jerk, 1e-9 * peak_jerk * (1.0 + 1e-12));
  EXPECT_GE(t.jerk, 0.95 * 1e-9 * peak_jerk);
}

TEST(CompiledRamp, IsContinuousThroughJerkAcrossPiecesAndExactAtTheEnds) {
  const BezierRamp ramp({5, 0.4554, {0.16, 0.24, 0.44}}, 748.9721, "accel");
  const std::optional<CompiledRamp> compiled = CompiledRamp::compile(ramp);
  ASSERT_TRUE(compiled);
  ASSERT_GT(compiled->piece_count(), 1);
  const RampErrorBound& b = compiled->bound();
  for (const double start : compiled->piece_starts()) {
    if (start == 0.0) continue;
    const State before = compiled->at(std::nextafter(start, 0.0));
    const State after = compiled->at(start);
    EXPECT_NEAR(before.position, after.position, 2 * b.position);
    EXPECT_NEAR(before.velocity, after.velocity, 2 * b.velocity);
    EXPECT_NEAR(before.acceleration, after.acceleration, 2 * b.acceleration);
    EXPECT_NEAR(before.jerk, after.jerk, 2 * b.jerk);
  }
  const State end = compiled->at(ramp.time());
  EXPECT_EQ(end.position, ramp.distance());
  EXPECT_EQ(end.velocity, ramp.velocity());
  EXPECT_EQ(compiled->at(-1.0).velocity, 0.0);
  const State last = compiled->at(std::nextafter(ramp.time(), 0.0));
  EXPECT_NEAR(last.position, ramp.distance(), b.position + 1e-12);
  EXPECT_NEAR(last.velocity, ramp.velocity(), b.velocity + 1e-12);
}

}  // namespace
}  // namespace takt
