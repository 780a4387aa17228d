#include "takt/coordinated/wafer_extremes.hpp"

#include <algorithm>
#include <array>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "stretches.hpp"
#include "takt/math/interval_roots.hpp"
#include "takt/math/small_polynomial.hpp"
#include "takt/metrics/profile_metrics.hpp"

namespace takt {
namespace {

// Values this close to the extreme count as reaching it (for "the earliest time" under rounding).
constexpr double kTieShare = 1e-12;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Every candidate extreme seen, so that the earliest of equal extremes can be told apart from rounding.
class Extremes {
 public:
  void acceleration(double t, double value) { accelerations_.push_back({t, value}); }
  void margin(double t, double value) { margins_.push_back({t, value}); }

  [[nodiscard]] WaferExtremes result() const {
    WaferExtremes e{0.0, 0.0, kInfinity, 0.0};
    for (const auto& [t, v] : accelerations_) e.peak_acceleration = std::max(e.peak_acceleration, v);
    for (const auto& [t, v] : margins_) e.min_margin = std::min(e.min_margin, v);
    e.peak_time =
        earliest(accelerations_, [&](double v) { return v >= e.peak_acceleration * (1.0 - kTieShare); });
    e.min_margin_time = earliest(margins_, [&](double v) { return v <= e.min_margin * (1.0 + kTieShare); });
    return e;
  }

 private:
  using Candidates = std::vector<std::pair<double, double>>;
  template <class Reaches>
  static double earliest(const Candidates& c, Reaches reaches) {
    double t = kInfinity;
    for (const auto& [time, v] : c) {
      if (reaches(v)) t = std::min(t, time);
    }
    return std::isfinite(t) ? t : 0.0;
  }
  Candidates accelerations_;
  Candidates margins_;
};

SmallPolynomial cubic_about_midpoint(const State& s) {
  const std::array<double, 4> c{s.position, s.velocity, s.acceleration / 2.0, s.jerk / 6.0};
  return SmallPolynomial(c);
}

// The extremes of a stretch [a, b] where every axis is a cubic in σ = t − (a + b)/2: |a|² = F(σ)
// (degree 14) peaks at a root of F′ or an end; the margin μ(g + z̈)/√F is least where
// 2·z⃛·F − (g + z̈)·F′ = 0 or at an end, and 0 where g + z̈ ≤ 0 (z̈ is linear, so at an end if anywhere).
template <class Motion>
void polynomial_stretch(const Motion& move, double a, double b, double gravity, Extremes& out) {
  const double mid = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  const MoveState s = move.at(mid);
  const SmallPolynomial r = cubic_about_midpoint(s.axes[Axis::kR]);
  const SmallPolynomial dr = r.derivative();
  const SmallPolynomial dth = cubic_about_midpoint(s.axes[Axis::kTheta]).derivative();
  const SmallPolynomial ddz = cubic_about_midpoint(s.axes[Axis::kZ]).derivative().derivative();
  const SmallPolynomial radial = dr.derivative() - r * dth * dth;
  const SmallPolynomial tangential = r * dth.derivative() + 2.0 * (dr * dth);
  const SmallPolynomial f = radial * radial + tangential * tangential;
  const SmallPolynomial df = f.derivative();
  const auto magnitude = [&](double x) { return std::sqrt(std::max(0.0, f(x))); };
  std::vector<double> peaks = interval_roots(df.to_polynomial(), -half, half);
  peaks.insert(peaks.begin(), -half);
  peaks.push_back(half);
  for (const double x : peaks) out.acceleration(mid + x, magnitude(x));

  const SmallPolynomial normal = SmallPolynomial(gravity) + ddz;
  const double mu = move.wafer().friction_coefficient;
  if (!(normal(-half) > 0.0)) out.margin(a, 0.0);
  if (!(normal(half) > 0.0)) out.margin(b, 0.0);
  std::vector<double> lows =
      interval_roots((2.0 * (ddz.derivative() * f) - normal * df).to_polynomial(), -half, half);
  lows.insert(lows.begin(), -half);
  lows.push_back(half);
  for (const double x : lows) out.margin(mid + x, slip_margin(mu, gravity, ddz(x), magnitude(x)));
}

template <class Motion>
double margin_at(const Motion& move, double t, double gravity) {
  const MoveState s = move.at(t);
  return slip_margin(move.wafer().friction_coefficient, gravity, s.axes[Axis::kZ].acceleration,
                     s.wafer.magnitude());
}

// A stretch where a Bezier axis moves: scanned at kScanPoints, each local extreme refined by Brent.
template <class Motion>
void scanned_stretch(const Motion& move, double a, double b, double gravity, Extremes& out) {
  std::array<double, kScanPoints + 1> t{};
  std::array<double, kScanPoints + 1> acc{};
  std::array<double, kScanPoints + 1> margin{};
  for (int i = 0; i <= kScanPoints; ++i) {
    t[std::size_t(i)] = i == kScanPoints ? b : a + (b - a) * i / kScanPoints;
    acc[std::size_t(i)] = move.at(t[std::size_t(i)]).wafer.magnitude();
    margin[std::size_t(i)] = margin_at(move, t[std::size_t(i)], gravity);
    out.acceleration(t[std::size_t(i)], acc[std::size_t(i)]);
    out.margin(t[std::size_t(i)], margin[std::size_t(i)]);
  }
  // Each sampled local extreme, the ends included (an extreme just inside an end shows there only),
  // refined over the samples either side of it.
  const auto refine = [&](std::size_t i, const auto& values, const auto& f, bool highest) {
    const double v = values[i];
    const bool left = i == 0 || (highest ? v >= values[i - 1] : v <= values[i - 1]);
    const bool right = i == kScanPoints || (highest ? v >= values[i + 1] : v <= values[i + 1]);
    if (!left || !right || !std::isfinite(v)) return;
    std::uintmax_t iterations = kMaxBrentIterations;
    const double lo = t[i == 0 ? 0 : i - 1];
    const double hi = t[i == kScanPoints ? i : i + 1];
    const auto [x, fx] = boost::math::tools::brent_find_minima(f, lo, hi, kBrentBits, iterations);
    if (highest) {
      out.acceleration(x, -fx);
    } else {
      out.margin(x, fx);
    }
  };
  const auto negative_acceleration = [&](double x) { return -move.at(x).wafer.magnitude(); };
  const auto margin_of = [&](double x) { return margin_at(move, x, gravity); };
  for (std::size_t i = 0; i <= kScanPoints; ++i) {
    if (acc[i] > 0.0) refine(i, acc, negative_acceleration, true);
    refine(i, margin, margin_of, false);
  }
}

// Between all breakpoints of all axes every stretch is smooth: a polynomial, or scanned.
template <class Motion>
WaferExtremes extremes_of(const Motion& move, double gravity) {
  Extremes out;
  out.acceleration(0.0, move.at(0.0).wafer.magnitude());
  out.margin(0.0, margin_at(move, 0.0, gravity));
  for_each_stretch(
      move, [&](double a, double b) { polynomial_stretch(move, a, b, gravity, out); },
      [&](double a, double b) { scanned_stretch(move, a, b, gravity, out); });
  return out.result();
}

}  // namespace

WaferExtremes wafer_extremes(const Move& move, double gravity) {
  return extremes_of(move, gravity);
}

WaferExtremes wafer_extremes(const Path& path, double gravity) {
  return extremes_of(path, gravity);
}

namespace {

template <class Motion>
double lowest_z_of(const Motion& motion) {
  double lowest = 0.0;
  for (const AxisMotion& z : motion.segments(Axis::kZ)) {
    const ProfileMetrics m = compute_metrics(z.profile);
    const double s = std::abs(z.scale);
    lowest = std::min(lowest, -(z.scale > 0.0 ? m.peak_deceleration : m.peak_acceleration) * s);
  }
  return lowest;
}

template <class Motion>
bool keeps_wafer(const Motion& motion) {
  const SlipCondition& w = motion.wafer();
  return wafer_extremes(motion).min_margin >= w.safety_factor &&
         lowest_z_of(motion) >= -w.gravity / w.safety_factor;
}

}  // namespace

double lowest_z_acceleration(const Move& move) {
  return lowest_z_of(move);
}
double lowest_z_acceleration(const Path& path) {
  return lowest_z_of(path);
}
bool slip_safe(const Move& move) {
  return keeps_wafer(move);
}
bool slip_safe(const Path& path) {
  return keeps_wafer(path);
}

}  // namespace takt
