#include "takt/metrics/rotary_acceleration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/bezier_reference.hpp"
#include "support/tolerances.hpp"
#include "takt/error.hpp"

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

TEST(RotaryAcceleration, AtLeastTheTangentialPeakAndTheCruiseCentripetal) {
  const BezierRamp ramp({3, 0.8207, {0.4090}}, 1.0436, "accel");  // Table 5 rotation
  const double peak = ramp_peak_rotary_acceleration(ramp);
  EXPECT_GE(peak, 1.0436 / (0.8207 * (1 - 0.4090)) * (1 - 1e-12));  // α at u = ½
  EXPECT_GE(peak, std::pow(1.0436, 2) * (1 - 1e-12));               // ω² at the ramp's end
}

}  // namespace
}  // namespace takt
