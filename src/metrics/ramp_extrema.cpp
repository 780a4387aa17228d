#include "takt/metrics/ramp_extrema.hpp"

#include <cmath>

#include "takt/math/interval_roots.hpp"

namespace takt {
namespace {

double acceleration(const BezierRamp& ramp, double u) {
  return ramp.state_at_parameter(u).acceleration;
}

double jerk(const BezierRamp& ramp, double u) {
  return ramp.state_at_parameter(u).jerk;
}

// Roots in u ∈ [0, 1] of a ramp polynomial held in s = u − ½.
std::vector<double> parameter_roots(const Polynomial& p) {
  std::vector<double> roots = interval_roots(p, -BezierRamp::kCenter, 1.0 - BezierRamp::kCenter);
  for (double& r : roots) r += BezierRamp::kCenter;
  return roots;
}

// Numerator of dj/du.
Polynomial jerk_slope_numerator(const BezierRamp& ramp) {
  const Polynomial dt = ramp.time_polynomial().derivative();
  const Polynomial& n = ramp.jerk_numerator();
  return n.derivative() * dt - 3.0 * (n * dt.derivative());
}

void consider_jerk(const BezierRamp& ramp, double u, double& best, double& best_u) {
  const double j = std::abs(jerk(ramp, u));
  if (j > best) {
    best = j;
    best_u = u;
  }
}

}  // namespace

RampExtrema ramp_extrema(const BezierRamp& ramp) {
  RampExtrema e;
  e.max_acceleration = e.min_acceleration = acceleration(ramp, 0.0);
  auto consider_acceleration = [&](double u) {
    const double a = acceleration(ramp, u);
    if (a > e.max_acceleration) {
      e.max_acceleration = a;
      e.max_acceleration_u = u;
    }
    if (a < e.min_acceleration) {
      e.min_acceleration = a;
      e.min_acceleration_u = u;
    }
  };
  consider_acceleration(1.0);
  for (const double u : parameter_roots(ramp.jerk_numerator())) consider_acceleration(u);

  consider_jerk(ramp, 0.0, e.max_abs_jerk, e.max_abs_jerk_u);
  consider_jerk(ramp, 1.0, e.max_abs_jerk, e.max_abs_jerk_u);
  for (const double u : parameter_roots(jerk_slope_numerator(ramp))) {
    consider_jerk(ramp, u, e.max_abs_jerk, e.max_abs_jerk_u);
  }
  return e;
}

double ramp_peak_jerk(const BezierRamp& ramp) {
  double best = 0.0;
  double best_u = 0.0;
  consider_jerk(ramp, 0.0, best, best_u);
  consider_jerk(ramp, 1.0, best, best_u);
  for (const double u : parameter_roots(jerk_slope_numerator(ramp))) consider_jerk(ramp, u, best, best_u);
  return best;
}

}  // namespace takt
