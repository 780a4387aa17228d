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
  void margin(double t, double value) {
    margins_.push_back({t, value});
    least_margin_ = std::min(least_margin_, value);
  }
  [[nodiscard]] double least_margin() const { return least_margin_; }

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
  double least_margin_ = kInfinity;
};

SmallPolynomial cubic_about_midpoint(const State& s) {
  const std::array<double, 4> c{s.position, s.velocity, s.acceleration / 2.0, s.jerk / 6.0};
  return SmallPolynomial(c);
}

// A stretch [a, b] where every axis is a cubic in σ = t − (a + b)/2: the wafer's squared
// acceleration |a|² = F(σ) (degree 14) and the normal force per unit mass g + z̈ (linear).
struct CubicStretch {
  double mid = 0.0, half = 0.0;
  SmallPolynomial f, df, ddz, normal;
  [[nodiscard]] double magnitude(double x) const { return std::sqrt(std::max(0.0, f(x))); }
};

template <class Motion>
CubicStretch cubic_stretch_of(const Motion& move, double a, double b, double gravity) {
  CubicStretch c;
  c.mid = 0.5 * (a + b);
  c.half = 0.5 * (b - a);
  const MoveState s = move.at(c.mid);
  const SmallPolynomial r = cubic_about_midpoint(s.axes[Axis::kR]);
  const SmallPolynomial dr = r.derivative();
  const SmallPolynomial dth = cubic_about_midpoint(s.axes[Axis::kTheta]).derivative();
  c.ddz = cubic_about_midpoint(s.axes[Axis::kZ]).derivative().derivative();
  const SmallPolynomial radial = dr.derivative() - r * dth * dth;
  const SmallPolynomial tangential = r * dth.derivative() + 2.0 * (dr * dth);
  c.f = radial * radial + tangential * tangential;
  c.df = c.f.derivative();
  c.normal = SmallPolynomial(gravity) + c.ddz;
  return c;
}

// The margin μ(g + z̈)/√F is least where 2·z⃛·F − (g + z̈)·F′ = 0 or at an end, and 0 where
// g + z̈ ≤ 0 (z̈ is linear, so at an end if anywhere).
void margin_at_ends(const CubicStretch& c, double mu, double gravity, Extremes& out) {
  if (!(c.normal(-c.half) > 0.0)) out.margin(c.mid - c.half, 0.0);
  if (!(c.normal(c.half) > 0.0)) out.margin(c.mid + c.half, 0.0);
  for (const double x : {-c.half, c.half})
    out.margin(c.mid + x, slip_margin(mu, gravity, c.ddz(x), c.magnitude(x)));
}

void margin_inside(const CubicStretch& c, double mu, double gravity, Extremes& out) {
  const std::vector<double> lows =
      interval_roots((2.0 * (c.ddz.derivative() * c.f) - c.normal * c.df).to_polynomial(), -c.half, c.half);
  for (const double x : lows) out.margin(c.mid + x, slip_margin(mu, gravity, c.ddz(x), c.magnitude(x)));
}

void margin_candidates(const CubicStretch& c, double mu, double gravity, Extremes& out) {
  margin_at_ends(c, mu, gravity, out);
  margin_inside(c, mu, gravity, out);
}

// The extremes of a cubic stretch: |a| peaks at a root of F′ or an end; the margin as above.
template <class Motion>
void polynomial_stretch(const Motion& move, double a, double b, double gravity, Extremes& out) {
  const CubicStretch c = cubic_stretch_of(move, a, b, gravity);
  std::vector<double> peaks = interval_roots(c.df.to_polynomial(), -c.half, c.half);
  peaks.insert(peaks.begin(), -c.half);
  peaks.push_back(c.half);
  for (const double x : peaks) out.acceleration(c.mid + x, c.magnitude(x));
  margin_candidates(c, move.wafer().friction_coefficient, gravity, out);
}

// A margin no instant of the stretch goes below: μ·min(g + z̈)/√(max F), F bounded by the sum of its
// coefficients' magnitudes times |σ|ᵏ ≤ halfᵏ (0 where the normal force may vanish).
double margin_floor(const CubicStretch& c, double mu) {
  double f_max = 0.0, power = 1.0;
  for (int k = 0; k <= c.f.degree(); ++k, power *= c.half)
    f_max += std::abs(c.f.coefficients()[std::size_t(k)]) * power;
  const double normal_min = c.normal(0.0) - std::abs(c.normal.derivative()(0.0)) * c.half;
  if (!(normal_min > 0.0)) return 0.0;
  if (f_max == 0.0) return kInfinity;
  return mu * normal_min / std::sqrt(f_max);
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

// The least margin alone, from the candidates extremes_of() finds: every stretch's ends first, then
// the roots sought only in the stretches whose floor lies below the least found so far (the others
// cannot hold it).
template <class Motion>
double least_margin_of(const Motion& move, double gravity) {
  const double mu = move.wafer().friction_coefficient;
  std::vector<CubicStretch> cubic;
  Extremes out;
  out.margin(0.0, margin_at(move, 0.0, gravity));
  for_each_stretch(
      move,
      [&](double a, double b) {
        cubic.push_back(cubic_stretch_of(move, a, b, gravity));
        margin_at_ends(cubic.back(), mu, gravity, out);
      },
      [&](double a, double b) { scanned_stretch(move, a, b, gravity, out); });
  for (const CubicStretch& c : cubic) {
    if (margin_floor(c, mu) < out.least_margin()) margin_inside(c, mu, gravity, out);
  }
  return out.least_margin();
}

}  // namespace

double least_margin(const Move& move) {
  return least_margin_of(move, move.wafer().gravity);
}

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
