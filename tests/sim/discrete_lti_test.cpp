#include "takt/sim/discrete_lti.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace takt {
namespace {

constexpr double kExact = 1e-12;  // an exact discretisation agrees with the closed form to rounding

TEST(DiscreteLti, FirstOrderLagMatchesItsClosedForm) {
  // ẋ = (u − x)/τ with u held: x(t) = 1 − e^{−t/τ} from rest.
  const double tau = 0.05, dt = 0.001;
  const std::vector<double> m = {-1.0 / tau, 1.0 / tau, 0.0, 0.0};
  DiscreteLti lti(m, 1, 1, dt);
  const double u = 1.0;
  for (int k = 1; k <= 200; ++k) {
    lti.step(std::span(&u, 1));
    EXPECT_NEAR(lti.state()[0], 1.0 - std::exp(-k * dt / tau), kExact);
  }
}

TEST(DiscreteLti, RampingInputIsIntegratedExactlyWithinAStep) {
  // ẍ = a, a′ = j: from rest with a = 0 and j = 1 held, x = t³/6 and ẋ = t²/2 — one step of any size.
  const std::vector<double> m = {0, 1, 0, 0,  //
                                 0, 0, 1, 0,  //
                                 0, 0, 0, 1,  //
                                 0, 0, 0, 0};
  const double dt = 0.3;
  DiscreteLti lti(m, 2, 2, dt);
  const double inputs[2] = {0.0, 1.0};
  lti.step(inputs);
  EXPECT_NEAR(lti.state()[0], dt * dt * dt / 6.0, kExact);
  EXPECT_NEAR(lti.state()[1], dt * dt / 2.0, kExact);
}

TEST(DiscreteLti, StepResponseOfAnUndampedModeIsOneMinusCosine) {
  // z″ + ω² z = u with u held from rest: z(t) = u·(1 − cos ωt)/ω², back to rest once a period.
  const double w = 2.0 * std::numbers::pi * 12.1, dt = 1e-4, u = 3.0;
  const std::vector<double> m = {0, 1, 0, -w * w, 0, 1, 0, 0, 0};
  DiscreteLti lti(m, 2, 1, dt);
  for (int k = 1; k <= 2000; ++k) {
    lti.step(std::span(&u, 1));
    EXPECT_NEAR(lti.state()[0] * w * w / u, 1.0 - std::cos(w * k * dt), 1e-9);
  }
  lti.reset();
  EXPECT_EQ(lti.state()[0], 0.0);
  EXPECT_EQ(lti.state()[1], 0.0);
}

}  // namespace
}  // namespace takt
