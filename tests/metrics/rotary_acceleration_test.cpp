#include "takt/metrics/rotary_acceleration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/bezier_reference.hpp"
#include "support/tolerances.hpp"
#include "takt/error.hpp"
#include "takt/profile/profile.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"

namespace takt {
namespace {

using test::kDenseSampling;

// Against 10⁵ points evaluated independently (de Casteljau), on random rotation ramps whose
// centripetal and tangential parts are of the same size.
TEST(RotaryAcceleration, EqualsDenseSamplingOnRandomRamps) {
  std::mt19937_64 rng(90);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  while (checked < 30) {
    const int degree = 3 + 2 * int(unit(rng) * 4);
    std::vector<double> ratios(size_t(degree - 2));
    for (size_t i = 0; i < ratios.size(); ++i)
      ratios[i] = (i == 0 || i % 2 == 1) ? 0.05 + 0.6 * unit(rng) : unit(rng);
    const double x1 = 0.3 + unit(rng), x2 = 0.5 + 1.5 * unit(rng);
    std::optional<BezierRamp> ramp;
    try {
      ramp.emplace(RampShape{degree, x1, ratios}, x2, "accel");
    } catch (const InputError&) {
      continue;
    }
    const auto reference = test::reference_ramp(x1, x2, ratios);
    double dense = 0.0;
    for (int k = 0; k <= 100000; ++k) {
      const auto p = test::reference_point(reference, k / 100000.0);
      dense = std::max(dense, std::sqrt(p.acceleration * p.acceleration + std::pow(p.velocity, 4)));
    }
    const double exact = ramp_peak_rotary_acceleration(*ramp);
    EXPECT_NEAR(exact, dense, kDenseSampling * dense) << "degree " << degree;
    EXPECT_GE(exact, dense * (1 - 1e-12));
    ++checked;
  }
}

// Constant-jerk profiles (time-optimal S-curves and trapezoids) whose ω⁴ rivals α²: every piece's
// peak, at its ends, where α = 0 or where ω³ = −j/2, against 10⁶ samples of the profile.
TEST(RotaryAcceleration, ConstantJerkProfilesEqualDenseSampling) {
  std::mt19937_64 rng(91);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int interior = 0;
  for (int n = 0; n < 40; ++n) {
    const double v = 0.8 + 1.5 * unit(rng), a = 1.0 + 3.0 * unit(rng), d = 1.0 + 3.0 * unit(rng);
    const MotionLimits limits{.velocity = v,
                              .acceleration = a,
                              .deceleration = d,
                              .jerk = a * (1.0 + 8.0 * unit(rng)),
                              .decel_jerk = d * (1.0 + 8.0 * unit(rng))};
    const double distance = 0.5 + 4.0 * unit(rng);
    const Profile p = n % 4 == 3 ? Profile(ProfileKind::kTrapezoid, trapezoid_profile(distance, limits))
                                 : Profile(ProfileKind::kTimeOptimal, time_optimal_profile(distance, limits));
    // The samples' largest, and their largest step: between two samples the magnitude rises by at
    // most about that (a trapezoid's α steps, a kink at a piece's end), so the peak lies within it.
    double dense = 0.0, step = 0.0, previous = 0.0;
    constexpr int kSamples = 1000000;
    for (int k = 0; k <= kSamples; ++k) {
      const State s = p.at(p.duration() * k / kSamples);
      const double g = std::hypot(s.acceleration, s.velocity * s.velocity);
      if (k > 0) step = std::max(step, std::abs(g - previous));
      dense = std::max(dense, g);
      previous = g;
    }
    const double exact = profile_peak_rotary_acceleration(p, 1.0);
    EXPECT_GE(exact, dense * (1 - 1e-12)) << n;
    if (p.kind() == ProfileKind::kTrapezoid) {
      // α steps: the peak is where the acceleration ends or the deceleration starts, at the peak ω.
      const double peak_speed = std::min(v, std::sqrt(2.0 * distance / (1.0 / a + 1.0 / d)));
      const double w2 = peak_speed * peak_speed;
      EXPECT_NEAR(exact, std::max(std::hypot(a, w2), std::hypot(d, w2)), 1e-12 * exact) << n;
      continue;
    }
    EXPECT_LE(exact, dense + step) << n;
    EXPECT_LT(step, 1e-4 * dense) << n;  // the samples are dense enough to tell
    // Count the moves whose peak no sample grid at 2 kHz would find (off the pieces' ends).
    double coarse = 0.0;
    for (int k = 0; k <= int(p.duration() * 2000.0); ++k) {
      const State s = p.at(k / 2000.0);
      coarse = std::max(coarse, std::hypot(s.acceleration, s.velocity * s.velocity));
    }
    interior += coarse < exact * (1 - 1e-9);
  }
  EXPECT_GT(interior, 0);  // the case the exact peak is for
}

TEST(RotaryAcceleration, AtLeastTheTangentialPeakAndTheCruiseCentripetal) {
  const BezierRamp ramp({3, 0.8207, {0.4090}}, 1.0436, "accel");  // Table 5 rotation
  const double peak = ramp_peak_rotary_acceleration(ramp);
  EXPECT_GE(peak, 1.0436 / (0.8207 * (1 - 0.4090)) * (1 - 1e-12));  // α at u = ½
  EXPECT_GE(peak, std::pow(1.0436, 2) * (1 - 1e-12));               // ω² at the ramp's end
}

}  // namespace
}  // namespace takt
