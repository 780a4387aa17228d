#include "takt/profile/bezier_ramp.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "takt/error.hpp"
#include "takt/math/interval_roots.hpp"
#include "takt/profile/valid_ranges.hpp"

namespace takt {
namespace {

// A ramp whose t′(u) dips below this share of its mean x1 is numerically a corner, not a curve.
constexpr double kMinRelativeTimeDerivative = 1e-6;
// Newton stops once the next step would change u by less than this (relative to rounding of u).
constexpr double kTargetParameterError = 1e-16;

std::string ratio_field(std::string_view field, int index) {
  return std::string(field) + ".ratios[" + std::to_string(index) + "]";
}

// Index of a ratio: 0 is P₁.x; then P₂.x, P₂.y, P₃.x, … so odd indices are times, even ≥ 2 velocities.
bool is_time_ratio(int index) {
  return index == 0 || index % 2 == 1;
}

}  // namespace

BezierRamp::BezierRamp(const RampShape& shape, double velocity, std::string_view field, TimeTable table)
    : degree_(shape.degree), time_(shape.time), velocity_(velocity) {
  const std::string f(field);
  take_shape(shape, f);
  build_polynomials();
  check_time_runs_forward(f);
  bound_newton_error();
  if (table == TimeTable::kBuild) build_table();
}

void BezierRamp::take_shape(const RampShape& shape, const std::string& f) {
  if (degree_ < kMinDegree || degree_ > kMaxDegree || degree_ % 2 == 0) {
    throw InputError(f + ".degree must be an odd integer from " + std::to_string(kMinDegree) + " to " +
                     std::to_string(kMaxDegree) + " (got " + std::to_string(degree_) + ")");
  }
  require_in_range(f + ".time", time_, kRampTimeRange);
  require_in_range("velocity", velocity_, kVelocityRange);
  const int n_ratios = degree_ - 2;
  if (int(shape.ratios.size()) != n_ratios) {
    throw InputError(f + ".ratios must hold " + std::to_string(n_ratios) + " numbers for degree " +
                     std::to_string(degree_) + " (got " + std::to_string(shape.ratios.size()) + ")");
  }
  for (int i = 0; i < n_ratios; ++i) {
    const double r = shape.ratios[size_t(i)];
    if (is_time_ratio(i) ? !(r > 0.0 && r < 1.0) : !(r >= 0.0 && r <= 1.0)) {
      throw InputError(ratio_field(f, i) +
                       (is_time_ratio(i) ? " (a time ratio) must lie in (0, 1)"
                                         : " (a velocity ratio) must lie in [0, 1]") +
                       " (got " + format_number(r) + ")");
    }
    ratios_[size_t(i)] = r;
  }
}

// t(u), v(u), their derivatives, the jerk's numerator and the position, about u = ½ (docs/method.md
// §1), copied into the evaluation kernel's layout.
void BezierRamp::build_polynomials() {
  const ControlPolygon polygon = control_points();
  t_ = Polynomial::from_bernstein(polygon.times, kCenter);
  v_ = Polynomial::from_bernstein(polygon.velocities, kCenter);
  dt_ = t_.derivative();
  ddt_ = dt_.derivative();
  dv_ = v_.derivative();
  jerk_numerator_ = dv_.derivative() * dt_ - dv_ * ddt_;
  jerk_numerator_slope_ = jerk_numerator_.derivative();
  const Polynomial antiderivative = (v_ * dt_).integral();
  position_ = antiderivative - Polynomial(std::array{antiderivative(-kCenter)});
  detail::with_degree(degree_, [&](auto n) {
    using L = detail::RampLayout<n>;
    static_assert(detail::RampLayout<kMaxDegree>::kSize == kKernelSize);
    auto put = [&](const Polynomial& p, int offset) {
      const auto c = p.coefficients();
      std::copy(c.begin(), c.end(), kernel_.begin() + offset);
    };
    put(t_, L::kT);
    put(dt_, L::kDt);
    put(ddt_, L::kDdt);
    put(v_, L::kV);
    put(dv_, L::kDv);
    put(jerk_numerator_, L::kJerkNum);
    put(jerk_numerator_slope_, L::kJerkNum1);
    put(position_, L::kPosition);
  });
}

// The smallest t′ lies at an end or where t″ vanishes; it must stay clearly positive.
void BezierRamp::check_time_runs_forward(const std::string& f) {
  min_dt_ = std::min(time_derivative(0.0), time_derivative(1.0));
  double min_at = time_derivative(0.0) <= time_derivative(1.0) ? 0.0 : 1.0;
  for (const double s : interval_roots(ddt_, -kCenter, 1.0 - kCenter)) {
    if (dt_(s) < min_dt_) {
      min_dt_ = dt_(s);
      min_at = s + kCenter;
    }
  }
  if (!(min_dt_ > kMinRelativeTimeDerivative * time_)) {
    throw InputError(f +
                     ".ratios make time run backwards inside the ramp (t'(u) = " + format_number(min_dt_) +
                     " s at u = " + format_number(min_at) + "; it must stay > 0): spread the time ratios");
  }
}

// Newton's error after a step δ is at most C·δ², C = max|t″| / (2·min t′); |t″| peaks at an end
// or where t‴ vanishes (docs/method.md §8).
void BezierRamp::bound_newton_error() {
  double max_ddt = std::max(std::abs(ddt_(-kCenter)), std::abs(ddt_(1.0 - kCenter)));
  for (const double s : interval_roots(ddt_.derivative(), -kCenter, 1.0 - kCenter)) {
    max_ddt = std::max(max_ddt, std::abs(ddt_(s)));
  }
  const double contraction = max_ddt / (2.0 * min_dt_);
  step_tolerance_ = contraction > 0.0 ? std::sqrt(kTargetParameterError / contraction) : 1.0;
}

void BezierRamp::build_table() {
  cells_per_second_ = kTableCells / time_;
  const double h = time_ / kTableCells;
  // Knots: u, du/dτ = 1/t′ and d²u/dτ² = −t″/t′³ at τ = k·h.
  std::array<double, kTableCells + 1> slope{}, curvature{};
  table_u_[0] = 0.0;
  table_u_[kTableCells] = 1.0;
  for (int k = 1; k < kTableCells; ++k) {
    const double tau = h * k;
    const double prev = table_u_[size_t(k - 1)];
    table_u_[size_t(k)] = solve(tau, prev + (tau - time_at(prev)) / time_derivative(prev), prev, 1.0);
  }
  for (int k = 0; k <= kTableCells; ++k) {
    const double s = table_u_[size_t(k)] - kCenter;
    const double d = dt_(s);
    slope[size_t(k)] = h / d;
    curvature[size_t(k)] = -h * h * ddt_(s) / (d * d * d);
  }
  // Quintic Hermite on x ∈ [0, 1] matching value, first and second derivative at both knots.
  for (int k = 0; k < kTableCells; ++k) {
    const auto i = size_t(k);
    const double y0 = table_u_[i], y1 = table_u_[i + 1];
    const double m0 = slope[i], m1 = slope[i + 1];
    const double c0 = curvature[i], c1 = curvature[i + 1];
    table_guess_[i] = {y0,
                       m0,
                       0.5 * c0,
                       10 * (y1 - y0) - 6 * m0 - 4 * m1 - 1.5 * c0 + 0.5 * c1,
                       -15 * (y1 - y0) + 8 * m0 + 7 * m1 + 1.5 * c0 - c1,
                       6 * (y1 - y0) - 3 * (m0 + m1) - 0.5 * (c0 - c1)};
  }
}

RampShape BezierRamp::shape() const {
  const auto r = ratios();
  return {degree_, time_, std::vector<double>(r.begin(), r.end())};
}

BezierRamp::ControlPolygon BezierRamp::control_points() const {
  const auto n = size_t(degree_);
  ControlPolygon p{std::vector<double>(n + 1), std::vector<double>(n + 1)};
  p.times[n] = time_;
  p.velocities[n] = velocity_;
  for (size_t i = 1; i <= (n - 1) / 2; ++i) {
    p.times[i] = (i == 1 ? ratios_[0] : ratios_[2 * i - 3]) * time_;
    // P₁ sits at zero velocity so that the ramp starts (and, mirrored, ends) at zero acceleration.
    p.velocities[i] = i == 1 ? 0.0 : ratios_[2 * i - 2] * velocity_;
    // Point symmetry about the ramp's midpoint.
    p.times[n - i] = time_ - p.times[i];
    p.velocities[n - i] = velocity_ - p.velocities[i];
  }
  return p;
}

double BezierRamp::parameter_at(double tau) const {
  if (!(tau > 0.0)) return 0.0;
  if (!(tau < time_)) return 1.0;
  if (!tabulated()) return solve(tau, tau / time_, 0.0, 1.0);
  const int cell = table_cell(tau);
  return solve(tau, table_guess(tau * cells_per_second_ - double(cell), cell), cell);
}

double BezierRamp::parameter_at(double tau, double guess) const {
  if (!(tau > 0.0)) return 0.0;
  if (!(tau < time_)) return 1.0;
  if (!tabulated()) return solve(tau, guess, 0.0, 1.0);
  return solve(tau, guess, table_cell(tau));
}

double BezierRamp::solve(double tau, double guess, int cell) const {
  // The table entries hold their τ only to rounding: widen the cell so that it surely brackets.
  constexpr double kCellSlack = 1e-14;
  return solve(tau, guess, std::max(0.0, table_u_[size_t(cell)] - kCellSlack),
               std::min(1.0, table_u_[size_t(cell) + 1] + kCellSlack));
}

double BezierRamp::solve(double tau, double guess, double lo, double hi) const {
  return detail::with_degree(degree_, [&](auto n) {
    return detail::RampKernel<n>::solve(kernel_.data(), tau, guess, lo, hi, step_tolerance_);
  });
}

State BezierRamp::state_at_parameter(double u) const {
  return detail::with_degree(degree_,
                             [&](auto n) { return detail::RampKernel<n>::state(kernel_.data(), u); });
}

State BezierRamp::state_by_newton(double tau, double guess, int cell) const {
  return detail::with_degree(degree_, [&](auto n) {
    State out;
    if (detail::RampKernel<n>::state_near(kernel_.data(), tau, guess, step_tolerance_, out)) return out;
    return detail::RampKernel<n>::state(kernel_.data(), solve(tau, guess, cell));
  });
}

}  // namespace takt
