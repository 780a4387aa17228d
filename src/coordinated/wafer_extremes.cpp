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

// Polynomials of fixed degree as their coefficients of 1, σ, σ², …: the products below unroll, where
// a SmallPolynomial's room for degree 16 was most of a stretch's cost.
template <std::size_t N>
using Coefficients = std::array<double, N>;

template <std::size_t N, std::size_t M>
Coefficients<N + M - 1> product(const Coefficients<N>& a, const Coefficients<M>& b) {
  Coefficients<N + M - 1> r{};
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = 0; j < M; ++j) r[i + j] += a[i] * b[j];
  }
  return r;
}

template <std::size_t N>
double value_at(const Coefficients<N>& c, double x) {
  double v = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) v = v * x + c[k];
  return v;
}

// The most |p(σ)| can be over |σ| ≤ half: the sum of its coefficients' magnitudes times halfᵏ.
template <std::size_t N>
double most_over(const Coefficients<N>& c, double half) {
  double most = 0.0, power = 1.0;
  for (const double ck : c) {
    most += std::abs(ck) * power;
    power *= half;
  }
  return most;
}

// A stretch [a, b] where every axis is a cubic in σ = t − (a + b)/2: the wafer's radial and
// tangential accelerations (degrees 7 and 4) and z̈ (linear). Its squared acceleration |a|² = F(σ)
// (degree 14) is built only where its roots are sought.
struct CubicStretch {
  double mid = 0.0, half = 0.0, gravity = 0.0;
  Coefficients<8> radial{};
  Coefficients<5> tangential{};
  Coefficients<2> ddz{};
  [[nodiscard]] double magnitude(double x) const {
    const double p = value_at(radial, x), q = value_at(tangential, x);
    return std::sqrt(p * p + q * q);
  }
  [[nodiscard]] double normal(double x) const { return gravity + value_at(ddz, x); }
  [[nodiscard]] Coefficients<15> squared_coefficients() const {
    Coefficients<15> f = product(radial, radial);
    const Coefficients<9> tangential2 = product(tangential, tangential);
    for (std::size_t k = 0; k < tangential2.size(); ++k) f[k] += tangential2[k];
    return f;
  }
  [[nodiscard]] SmallPolynomial squared() const { return SmallPolynomial(squared_coefficients()); }
};

template <class Motion>
CubicStretch cubic_stretch_of(const Motion& move, double a, double b, double gravity) {
  CubicStretch c;
  c.mid = 0.5 * (a + b);
  c.half = 0.5 * (b - a);
  c.gravity = gravity;
  const MoveState s = move.at(c.mid);
  const State& rs = s.axes[Axis::kR];
  const State& th = s.axes[Axis::kTheta];
  const State& zs = s.axes[Axis::kZ];
  // r and its rates, θ̇ and its rate, z̈, each about the middle.
  const Coefficients<4> r{rs.position, rs.velocity, rs.acceleration / 2.0, rs.jerk / 6.0};
  const Coefficients<3> dr{rs.velocity, rs.acceleration, rs.jerk / 2.0};
  const Coefficients<2> ddr{rs.acceleration, rs.jerk};
  const Coefficients<3> dth{th.velocity, th.acceleration, th.jerk / 2.0};
  const Coefficients<2> ddth{th.acceleration, th.jerk};
  c.ddz = {zs.acceleration, zs.jerk};
  // radial = r̈ − r·θ̇², tangential = r·θ̈ + 2·ṙ·θ̇.
  c.radial = product(r, product(dth, dth));
  for (double& k : c.radial) k = -k;
  c.radial[0] += ddr[0];
  c.radial[1] += ddr[1];
  const Coefficients<5> turning = product(r, ddth), coriolis = product(dr, dth);
  for (std::size_t k = 0; k < c.tangential.size(); ++k) c.tangential[k] = turning[k] + 2.0 * coriolis[k];
  return c;
}

// The margin μ(g + z̈)/√F is least where 2·z⃛·F − (g + z̈)·F′ = 0 or at an end, and 0 where
// g + z̈ ≤ 0 (z̈ is linear, so at an end if anywhere).
void margin_at_ends(const CubicStretch& c, double mu, Extremes& out) {
  for (const double x : {-c.half, c.half}) {
    if (!(c.normal(x) > 0.0)) out.margin(c.mid + x, 0.0);
    out.margin(c.mid + x, slip_margin(mu, c.gravity, value_at(c.ddz, x), c.magnitude(x)));
  }
}

void margin_inside(const CubicStretch& c, const SmallPolynomial& f, double mu, Extremes& out) {
  const SmallPolynomial normal(c.gravity + c.ddz[0], c.ddz[1]);
  const std::vector<double> lows =
      interval_roots((2.0 * c.ddz[1] * f - normal * f.derivative()).to_polynomial(), -c.half, c.half);
  for (const double x : lows)
    out.margin(c.mid + x, slip_margin(mu, c.gravity, value_at(c.ddz, x), c.magnitude(x)));
}

// The extremes of a cubic stretch: |a| peaks at a root of F′ or an end; the margin as above.
template <class Motion>
void polynomial_stretch(const Motion& move, double a, double b, double gravity, Extremes& out) {
  const CubicStretch c = cubic_stretch_of(move, a, b, gravity);
  const SmallPolynomial f = c.squared();
  std::vector<double> peaks = interval_roots(f.derivative().to_polynomial(), -c.half, c.half);
  peaks.insert(peaks.begin(), -c.half);
  peaks.push_back(c.half);
  for (const double x : peaks) out.acceleration(c.mid + x, c.magnitude(x));
  const double mu = move.wafer().friction_coefficient;
  margin_at_ends(c, mu, out);
  margin_inside(c, f, mu, out);
}

// A margin no instant of the stretch goes below: μ·min(g + z̈)/√(max F), F (its coefficients `f`)
// bounded by the sum of their magnitudes times |σ|ᵏ ≤ halfᵏ (0 where the normal force may vanish).
double margin_floor(const CubicStretch& c, const Coefficients<15>& f, double mu) {
  const double normal_min = c.gravity + c.ddz[0] - std::abs(c.ddz[1]) * c.half;
  if (!(normal_min > 0.0)) return 0.0;
  const double f_max = most_over(f, c.half);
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
        margin_at_ends(cubic.back(), mu, out);
      },
      [&](double a, double b) { scanned_stretch(move, a, b, gravity, out); });
  for (const CubicStretch& c : cubic) {
    const Coefficients<15> f = c.squared_coefficients();
    if (margin_floor(c, f, mu) < out.least_margin()) margin_inside(c, SmallPolynomial(f), mu, out);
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
