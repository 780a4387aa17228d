#include "takt/metrics/shaped_peaks.hpp"

#include <gtest/gtest.h>

#include <iomanip>
#include <memory>
#include <random>

#include "support/dense_search.hpp"
#include "support/paper_moves.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/profile.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"

namespace takt {
namespace {

const MotionLimits kLimits{.velocity = 800.0,
                           .acceleration = 1709.0,
                           .deceleration = 1689.0,
                           .jerk = 20000.0,
                           .decel_jerk = 15000.0};

Profile trapezoid() {
  return Profile(ProfileKind::kTrapezoid, trapezoid_profile(680.0, kLimits));
}
Profile time_optimal() {
  return Profile(ProfileKind::kTimeOptimal, time_optimal_profile(680.0, kLimits));
}
using test::table9;

ShapedProfile shaped(const Profile& base, const std::vector<double>& times,
                     const std::vector<double>& amplitudes) {
  return ShapedProfile(std::make_shared<const Profile>(base), impulse_shaper(times, amplitudes));
}

// The largest of f over the shaped profile by an independent dense scan, refined (golden section).
template <class F>
double dense(const ShapedProfile& s, F f) {
  return test::dense_max([&](double t) { return f(s.at(t)); }, 0.0, s.duration(), 100000).value;
}

// Two impulses 1.5 and −0.5, τ apart: on the trapezoid the acceleration steps to 1.5·a for τ, the
// deceleration to 1.5·d, and the velocity overshoots by a·τ/2 where the accel phase ends.
TEST(ShapedPeaks, ANegativeImpulseOvershootsTheBaseByTheAnalyticAmounts) {
  const double tau = 0.03;
  const ShapedPeaks p = shaped_peaks(shaped(trapezoid(), {0.0, tau}, {1.5, -0.5}));
  EXPECT_NEAR(p.acceleration, 1.5 * kLimits.acceleration, 1e-9);
  EXPECT_NEAR(p.deceleration, 1.5 * kLimits.deceleration, 1e-9);
  EXPECT_NEAR(p.velocity, kLimits.velocity + 0.5 * kLimits.acceleration * tau, 1e-9);
}

TEST(ShapedPeaks, NonNegativeImpulsesNeverExceedTheBase) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> spacing(0.005, 0.1), share(0.0, 1.0);
  for (const Profile& base : {trapezoid(), time_optimal(), table9()}) {
    const ProfileMetrics b = compute_metrics(base);
    for (int k = 0; k < 8; ++k) {
      const double a2 = share(rng) * 0.6, a3 = share(rng) * 0.3;
      const double t2 = spacing(rng), t3 = t2 + spacing(rng);
      const ShapedPeaks p = shaped_peaks(shaped(base, {0.0, t2, t3}, {1.0 - a2 - a3, a2, a3}));
      const double slack = 1e-12;
      EXPECT_LE(p.velocity, b.peak_velocity * (1 + slack));
      EXPECT_LE(p.acceleration, b.peak_acceleration * (1 + slack));
      EXPECT_LE(p.deceleration, b.peak_deceleration * (1 + slack));
      if (std::isfinite(b.peak_jerk)) EXPECT_LE(p.jerk, b.peak_jerk * (1 + slack));
    }
  }
}

// With negative impulses too, the peaks are a dense scan's maxima (never below them, and the scan
// comes within its resolution of them).
TEST(ShapedPeaks, EqualADenseScansMaximaWithNegativeImpulses) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> spacing(0.005, 0.08), amplitude(-0.8, 0.8);
  for (const Profile& base : {trapezoid(), time_optimal(), table9()}) {
    for (int k = 0; k < 3; ++k) {
      const double a2 = amplitude(rng), a3 = amplitude(rng);
      const double t2 = spacing(rng), t3 = t2 + spacing(rng);
      const ShapedProfile s = shaped(base, {0.0, t2, t3}, {1.0 - a2 - a3, a2, a3});
      const ShapedPeaks p = shaped_peaks(s);
      const double v = dense(s, [](const State& x) { return x.velocity; });
      const double a = dense(s, [](const State& x) { return x.acceleration; });
      const double d = dense(s, [](const State& x) { return -x.acceleration; });
      const double j = dense(s, [](const State& x) { return std::abs(x.jerk); });
      const double rel = 1e-7;
      EXPECT_NEAR(p.velocity, v, rel * v);
      EXPECT_GE(p.velocity, v * (1 - 1e-12));
      EXPECT_NEAR(p.acceleration, a, rel * a);
      EXPECT_GE(p.acceleration, a * (1 - 1e-12))
          << std::setprecision(17) << p.acceleration << " " << a << " kind " << int(base.kind()) << " t "
          << t2 << " " << t3 << " A " << a2 << " " << a3;
      EXPECT_NEAR(p.deceleration, d, rel * d);
      EXPECT_GE(p.deceleration, d * (1 - 1e-12));
      if (base.kind() != ProfileKind::kTrapezoid) {
        EXPECT_NEAR(p.jerk, j, rel * j);
        EXPECT_GE(p.jerk, j * (1 - 1e-9));
      }
    }
  }
}

}  // namespace
}  // namespace takt
