#include "takt/metrics/profile_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/bezier_reference.hpp"
#include "support/tolerances.hpp"
#include "takt/error.hpp"
#include "takt/metrics/ramp_extrema.hpp"

namespace takt {
namespace {

using test::kDenseSampling;
using test::kRoundoff;

TEST(RampExtrema, CubicPeakAccelerationIsAtMidRamp) {
  for (const double c : {0.2, 0.375, 0.4032, 0.6, 0.95}) {
    const double x1 = 0.8, x2 = 650.0;
    const RampExtrema e = ramp_extrema(BezierRamp({3, x1, {c}}, x2, "accel"));
    EXPECT_NEAR(e.max_acceleration, x2 / (x1 * (1 - c)), kRoundoff * 1e3 * x2) << "c = " << c;
    EXPECT_NEAR(e.max_acceleration_u, 0.5, 1e-9);
  }
}

TEST(RampExtrema, CubicPeakJerkFollowsEq4AboveThreeEighthsAndTheEndsBelow) {
  const double x1 = 1.0469, x2 = 647.8219;
  for (const double c : {0.375, 0.4032, 0.5, 0.7, 0.9}) {
    const double eq4 =
        50 * std::sqrt(5.0) * x2 * c / (81 * x1 * x1 * std::pow(1 - c, 2.5) * std::sqrt(3 * c - 1));
    EXPECT_NEAR(ramp_peak_jerk(BezierRamp({3, x1, {c}}, x2, "accel")), eq4, 1e-10 * eq4) << "c = " << c;
  }
  for (const double c : {0.1, 0.25, 0.37}) {
    const double end = 2 * x2 / (3 * x1 * x1 * c * c);
    EXPECT_NEAR(ramp_peak_jerk(BezierRamp({3, x1, {c}}, x2, "accel")), end, 1e-10 * end) << "c = " << c;
  }
}

TEST(ProfileMetrics, Table5QuinticExceedsItsAccelerationLimitWhenComputedExactly) {
  // a(½) = 1709 mm/s², the paper's limit; the true peak is ≈ 1926.36 mm/s² at u ≈ 0.227.
  const BezierRamp ramp({5, 0.4554, {0.16, 0.24, 0.44}}, 748.9721, "accel");
  EXPECT_NEAR(ramp.state_at_parameter(0.5).acceleration, 1709.0, 1.0);
  const RampExtrema e = ramp_extrema(ramp);
  EXPECT_NEAR(e.max_acceleration, 1926.36, 0.01);
  EXPECT_NEAR(e.max_acceleration_u, 0.227, 0.001);
  const ProfileMetrics m = compute_metrics(Profile(BezierProfile(680.0, 748.9721, ramp.shape())));
  EXPECT_NEAR(m.peak_acceleration, e.max_acceleration, kRoundoff * 2000);
  EXPECT_NEAR(m.peak_deceleration, e.max_acceleration, kRoundoff * 2000);
  EXPECT_NEAR(m.travel_time, 1.3633, test::kTableRounding);
}

TEST(ProfileMetrics, AsymmetricProfileTakesEachRampsOwnPeaks) {
  const BezierProfile p(680.0, 748.9721, {5, 0.4554, {0.16, 0.24, 0.44}}, RampShape{3, 0.7890, {0.3972}});
  const ProfileMetrics m = compute_metrics(Profile(p));
  EXPECT_NEAR(m.peak_deceleration, 748.9721 / (0.7890 * (1 - 0.3972)), kRoundoff * 2000);
  EXPECT_NEAR(m.peak_acceleration, 1926.36, 0.01);
  EXPECT_EQ(m.accel_time, 0.4554);
  EXPECT_EQ(m.decel_time, 0.7890);
  EXPECT_NEAR(m.travel_time, m.accel_time + m.cruise_time + m.decel_time, kRoundoff);
}

// Random valid ramps of degree 3 to 11: the exact peak |jerk| and acceleration against the largest of
// 10⁵ points evaluated independently (de Casteljau on the hodographs).
TEST(RampExtrema, ExactPeaksEqualDenseSamplingOnRandomRamps) {
  std::mt19937_64 rng(2157);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int kRamps = 40;
  constexpr int kPoints = 100000;
  int checked = 0;
  while (checked < kRamps) {
    const int degree = 3 + 2 * int(unit(rng) * 5);
    std::vector<double> ratios(size_t(degree - 2));
    for (size_t i = 0; i < ratios.size(); ++i)
      ratios[i] = (i == 0 || i % 2 == 1) ? 0.02 + 0.9 * unit(rng) : unit(rng);
    const double x1 = 0.05 + 2 * unit(rng), x2 = 0.1 + 1000 * unit(rng);
    std::optional<BezierRamp> ramp;
    try {
      ramp.emplace(RampShape{degree, x1, ratios}, x2, "accel");
    } catch (const InputError&) {
      continue;  // t′(u) ≤ 0 somewhere: not a ramp
    }
    const auto reference = test::reference_ramp(x1, x2, ratios);
    double dense_jerk = 0.0, dense_max_a = -INFINITY, dense_min_a = INFINITY;
    for (int k = 0; k <= kPoints; ++k) {
      const test::ReferencePoint p = test::reference_point(reference, double(k) / kPoints);
      dense_jerk = std::max(dense_jerk, std::abs(p.jerk));
      dense_max_a = std::max(dense_max_a, p.acceleration);
      dense_min_a = std::min(dense_min_a, p.acceleration);
    }
    const RampExtrema e = ramp_extrema(*ramp);
    EXPECT_NEAR(e.max_abs_jerk, dense_jerk, kDenseSampling * dense_jerk) << "degree " << degree;
    EXPECT_GE(e.max_abs_jerk, dense_jerk * (1 - kRoundoff));
    EXPECT_NEAR(ramp_peak_jerk(*ramp), e.max_abs_jerk, kRoundoff * e.max_abs_jerk);
    const double scale = std::max(std::abs(dense_max_a), std::abs(dense_min_a));
    EXPECT_NEAR(e.max_acceleration, dense_max_a, kDenseSampling * scale) << "degree " << degree;
    EXPECT_NEAR(e.min_acceleration, dense_min_a, kDenseSampling * scale) << "degree " << degree;
    ++checked;
  }
}

}  // namespace
}  // namespace takt
