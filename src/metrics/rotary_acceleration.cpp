#include "takt/metrics/rotary_acceleration.hpp"

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>

#include "takt/math/bisection.hpp"
#include "takt/profile/breakpoints.hpp"
#include "takt/profile/profile.hpp"
#include "takt/profile/sampling.hpp"

namespace takt {
namespace {

constexpr int kScan = 512;
constexpr int kBisections = 60;
constexpr double kRootWidth = 1e-16;  // in s: a root of the slope to the last bits

// Between two breakpoints of a constant-jerk profile (time-optimal, S-curve, trapezoid, or one of them
// shaped) the jerk j is constant: from the piece's middle, α = a + jτ and ω = w + aτ + jτ²/2, exact
// up to the piece's ends from inside (where a trapezoid's α steps). d(α² + ω⁴)/dτ = 2α·(j + 2ω³): the
// peak lies at the ends, where α = 0, or where ω = ∛(−j/2), the roots of a quadratic in τ.
double constant_jerk_peak(const Profile& profile) {
  const std::vector<double> b = breakpoints(profile);
  double peak = 0.0;
  for (std::size_t i = 0; i + 1 < b.size(); ++i) {
    const double half = 0.5 * (b[i + 1] - b[i]);
    const State s = profile.at(b[i] + half);
    const double j = s.jerk, a = s.acceleration, w = s.velocity;
    const auto magnitude = [&](double tau) {
      const double omega = w + tau * (a + 0.5 * j * tau);
      return std::hypot(a + j * tau, omega * omega);
    };
    peak = std::max({peak, magnitude(-half), magnitude(half)});
    // NaN where there is no root (Boost's convention): no candidate.
    const auto [first, second] = boost::math::tools::quadratic_roots(0.5 * j, a, w - std::cbrt(-0.5 * j));
    for (const double tau : {j != 0.0 ? -a / j : NAN, first, second}) {
      if (std::abs(tau) < half) peak = std::max(peak, magnitude(tau));
    }
  }
  return peak;
}

}  // namespace

double ramp_peak_rotary_acceleration(const BezierRamp& ramp) {
  const Polynomial& t = ramp.time_polynomial();
  const Polynomial dt = t.derivative();
  const Polynomial& v = ramp.velocity_polynomial();
  const Polynomial dv = v.derivative();
  const Polynomial& num = ramp.jerk_numerator();
  // Both factors of the derivative, in s = u − ½.
  auto slope_sign = [&](double s) {
    const double d = dt(s);
    const double w = v(s);
    return dv(s) * (num(s) + 2.0 * w * w * w * d * d * d);
  };
  auto magnitude = [&](double s) {
    const double a = dv(s) / dt(s);
    const double w = v(s);
    return std::sqrt(a * a + w * w * w * w);
  };
  constexpr double lo = -BezierRamp::kCenter;
  constexpr double hi = 1.0 - BezierRamp::kCenter;
  double peak = std::max(magnitude(lo), magnitude(hi));
  double s0 = lo;
  double f0 = slope_sign(s0);
  for (int k = 1; k <= kScan; ++k) {
    const double s1 = lo + (hi - lo) * k / kScan;
    const double f1 = slope_sign(s1);
    if ((f0 > 0.0 && f1 < 0.0) || (f0 < 0.0 && f1 > 0.0)) {
      const bool rising_at_s0 = f0 > 0.0;
      const auto like_s0 = [&](double s) { return (slope_sign(s) > 0.0) == rising_at_s0; };
      const Bracket root = bisect({s0, s1}, like_s0, kBisections, kRootWidth);
      peak = std::max(peak, magnitude(0.5 * (root.lo + root.hi)));
    }
    peak = std::max(peak, magnitude(s1));
    s0 = s1;
    f0 = f1;
  }
  return peak;
}

double profile_peak_rotary_acceleration(const Profile& profile, double rate) {
  if (const BezierProfile* b = profile.bezier()) {
    return std::max(ramp_peak_rotary_acceleration(b->accel()), ramp_peak_rotary_acceleration(b->decel()));
  }
  if (profile.kind() != ProfileKind::kBezier) return constant_jerk_peak(profile);
  double peak = 0.0;  // a shaped Bezier profile: smooth between its copies' ramp ends
  for_each_sample(profile, rate, [&](double, const State& s) {
    peak = std::max(peak, std::hypot(s.acceleration, s.velocity * s.velocity));
  });
  return peak;
}

}  // namespace takt
