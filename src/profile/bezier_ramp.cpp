#include "takt/profile/bezier_ramp.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "takt/error.hpp"
#include "takt/math/interval_roots.hpp"

namespace takt {
namespace {

// A ramp whose t′(u) dips below this share of its mean x1 is numerically a corner, not a curve.
constexpr double kMinRelativeTimeDerivative = 1e-6;
// Newton stops once the next step would change u by less than this (relative to rounding of u).
constexpr double kTargetParameterError = 1e-16;
constexpr int kMaxSolveIterations = 100;

std::string ratio_field(std::string_view field, int index) {
  return std::string(field) + ".ratios[" + std::to_string(index) + "]";
}

// Index of a ratio: 0 is P₁.x; then P₂.x, P₂.y, P₃.x, … so odd indices are times, even ≥ 2 velocities.
bool is_time_ratio(int index) { return index == 0 || index % 2 == 1; }

}  // namespace

BezierRamp::BezierRamp(const RampShape& shape, double velocity, std::string_view field)
    : degree_(shape.degree), time_(shape.time), velocity_(velocity) {
  const std::string f(field);
  if (degree_ < kMinDegree || degree_ > kMaxDegree || degree_ % 2 == 0) {
    throw InputError(f + ".degree must be an odd integer from " + std::to_string(kMinDegree) + " to " +
                     std::to_string(kMaxDegree) + " (got " + std::to_string(degree_) + ")");
  }
  if (!std::isfinite(time_) || time_ <= 0.0) {
    throw InputError(f + ".time must be a finite number > 0 s (got " + format_number(time_) + ")");
  }
  if (!std::isfinite(velocity_) || velocity_ <= 0.0) {
    throw InputError("velocity must be a finite number > 0 (got " + format_number(velocity_) + ")");
  }
  const int n_ratios = degree_ - 2;
  if (int(shape.ratios.size()) != n_ratios) {
    throw InputError(f + ".ratios must hold " + std::to_string(n_ratios) + " numbers for degree " +
                     std::to_string(degree_) + " (got " + std::to_string(shape.ratios.size()) + ")");
  }
  for (int i = 0; i < n_ratios; ++i) {
    const double r = shape.ratios[size_t(i)];
    if (is_time_ratio(i) ? !(r > 0.0 && r < 1.0) : !(r >= 0.0 && r <= 1.0)) {
      throw InputError(ratio_field(f, i) + (is_time_ratio(i) ? " (a time ratio) must lie in (0, 1)"
                                                             : " (a velocity ratio) must lie in [0, 1]") +
                       " (got " + format_number(r) + ")");
    }
    ratios_[size_t(i)] = r;
  }

  const std::vector<double> xs = control_times();
  const std::vector<double> ys = control_velocities();
  t_ = Polynomial::from_bernstein(xs, kCenter);
  v_ = Polynomial::from_bernstein(ys, kCenter);
  dt_ = t_.derivative();
  dv_ = v_.derivative();
  const Polynomial ddt = dt_.derivative();
  jerk_numerator_ = dv_.derivative() * dt_ - dv_ * ddt;
  const Polynomial antiderivative = (v_ * dt_).integral();
  position_ = antiderivative - Polynomial(std::array{antiderivative(-kCenter)});

  // The smallest t′ lies at an end or where t″ vanishes.
  min_dt_ = std::min(time_derivative(0.0), time_derivative(1.0));
  double min_at = time_derivative(0.0) <= time_derivative(1.0) ? 0.0 : 1.0;
  for (const double s : interval_roots(ddt, -kCenter, 1.0 - kCenter)) {
    if (dt_(s) < min_dt_) {
      min_dt_ = dt_(s);
      min_at = s + kCenter;
    }
  }
  if (!(min_dt_ > kMinRelativeTimeDerivative * time_)) {
    throw InputError(f + ".ratios make time run backwards inside the ramp (t'(u) = " + format_number(min_dt_) +
                     " s at u = " + format_number(min_at) + "; it must stay > 0): spread the time ratios");
  }

  // Newton's error after a step s is at most C·s², C = max|t″| / (2·min t′); max|t″| is bounded by
  // the largest Bernstein coefficient of t″.
  double max_ddt = 0.0;
  for (size_t i = 0; i + 2 < xs.size(); ++i) max_ddt = std::max(max_ddt, std::abs(xs[i + 2] - 2 * xs[i + 1] + xs[i]));
  max_ddt *= double(degree_) * double(degree_ - 1);
  const double contraction = max_ddt / (2.0 * min_dt_);
  step_tolerance_ = contraction > 0.0 ? std::sqrt(kTargetParameterError / contraction) : 1.0;

  table_u_[0] = 0.0;
  table_u_[kTableIntervals] = 1.0;
  for (int k = 1; k < kTableIntervals; ++k) {
    const double tau = time_ * double(k) / kTableIntervals;
    const double prev = table_u_[size_t(k - 1)];
    table_u_[size_t(k)] = solve(tau, prev + (tau - time_at(prev)) / time_derivative(prev), prev, 1.0);
  }
  for (int k = 0; k <= kTableIntervals; ++k) table_slope_[size_t(k)] = 1.0 / time_derivative(table_u_[size_t(k)]);
}

RampShape BezierRamp::shape() const {
  const auto r = ratios();
  return {degree_, time_, std::vector<double>(r.begin(), r.end())};
}

std::vector<double> BezierRamp::control_times() const {
  const int n = degree_;
  std::vector<double> xs(size_t(n) + 1);
  xs[0] = 0.0;
  xs[size_t(n)] = time_;
  for (int i = 1; i <= (n - 1) / 2; ++i) {
    const double ratio = i == 1 ? ratios_[0] : ratios_[size_t(2 * i - 3)];
    xs[size_t(i)] = ratio * time_;
    xs[size_t(n - i)] = time_ - xs[size_t(i)];  // point symmetry about the ramp's midpoint
  }
  return xs;
}

std::vector<double> BezierRamp::control_velocities() const {
  const int n = degree_;
  std::vector<double> ys(size_t(n) + 1);
  ys[0] = 0.0;
  ys[size_t(n)] = velocity_;
  for (int i = 1; i <= (n - 1) / 2; ++i) {
    // P₁ sits at zero velocity so that the ramp starts (and, mirrored, ends) at zero acceleration.
    ys[size_t(i)] = i == 1 ? 0.0 : ratios_[size_t(2 * i - 2)] * velocity_;
    ys[size_t(n - i)] = velocity_ - ys[size_t(i)];
  }
  return ys;
}

double BezierRamp::parameter_at(double tau) const {
  if (!(tau > 0.0)) return 0.0;
  if (!(tau < time_)) return 1.0;
  const double x = tau * (kTableIntervals / time_);
  const int k = std::min(int(x), kTableIntervals - 1);
  const double s = x - double(k);
  const double h = time_ / kTableIntervals;
  const double u0 = table_u_[size_t(k)];
  const double u1 = table_u_[size_t(k) + 1];
  // Cubic Hermite through the neighbouring table entries.
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double guess = (2 * s3 - 3 * s2 + 1) * u0 + (s3 - 2 * s2 + s) * h * table_slope_[size_t(k)] +
                       (-2 * s3 + 3 * s2) * u1 + (s3 - s2) * h * table_slope_[size_t(k) + 1];
  return solve(tau, guess, k);
}

double BezierRamp::parameter_at(double tau, double guess) const {
  if (!(tau > 0.0)) return 0.0;
  if (!(tau < time_)) return 1.0;
  return solve(tau, guess, std::min(int(tau * (kTableIntervals / time_)), kTableIntervals - 1));
}

double BezierRamp::solve(double tau, double guess, int cell) const {
  // The table entries hold their τ only to rounding: widen the cell so that it surely brackets.
  constexpr double kCellSlack = 1e-14;
  return solve(tau, guess, std::max(0.0, table_u_[size_t(cell)] - kCellSlack),
               std::min(1.0, table_u_[size_t(cell) + 1] + kCellSlack));
}

double BezierRamp::solve(double tau, double guess, double lo, double hi) const {
  // Newton on t(u) = τ, kept inside a bracket that shrinks every step; bisection when Newton leaves
  // it. Only a small Newton step means convergence; a bisection step never does.
  double u = (guess >= lo && guess <= hi) ? guess : 0.5 * (lo + hi);
  for (int i = 0; i < kMaxSolveIterations; ++i) {
    const double residual = time_at(u) - tau;
    if (residual == 0.0) return u;
    if (residual < 0.0) {
      lo = u;
    } else {
      hi = u;
    }
    const double next = u - residual / time_derivative(u);
    if (next >= lo && next <= hi) {
      const double step = next - u;
      u = next;
      if (std::abs(step) <= step_tolerance_) break;
    } else {
      u = 0.5 * (lo + hi);
    }
    if (hi - lo <= 4 * kTargetParameterError) break;
  }
  return u;
}

}  // namespace takt
