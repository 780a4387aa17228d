#pragma once

// The interpolation error of a compiled ramp's piece, bounded from the ramp's tenth to twelfth time
// derivatives by the interpolation's Peano kernel (docs/method.md §16). Internal to the profile
// module.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <utility>

#include "hermite_piece.hpp"
#include "takt/math/bernstein.hpp"
#include "takt/math/integer_power.hpp"

namespace takt::detail {

// The interpolation error of the exact data (docs/method.md §16). In local time x ∈ [0, 1] the error
// of the degree-9 Hermite interpolant is e(x) = ∫ K(x, s)·f⁽¹⁰⁾(s) ds for its Peano kernel K. With
// f⁽¹⁰⁾(s) = F₀ + F₁·(s − x₀) + R(s), the first two terms give exactly w(x)·(α + β·x), where
// w = x⁵(x − 1)⁵/10! (the error of x¹⁰/10!; x¹¹'s is x⁵(x − 1)⁵(x + 5)), α = F₀ + F₁·(5/11 − x₀) and
// β = F₁/11. The rest is at most sup|f⁽¹²⁾|/2 · ∫|K_j|·(s − x₀)² ≤ sup|f⁽¹²⁾|·(kSpread[j] + (x₀ −
// ½)²·kPeano[j]). kPeano[j] = sup over x of ∫|K_j(x, s)| ds and kSpread[j] = sup over x of ∫|K_j(x, s)|·(s −
// ½)² ds, both by quadrature and rounded up by 2 % (K_j: the kernel of the j-th derivative).
inline constexpr std::array<double, kBoundedOrders> kPeano{2.75e-10, 1.143e-9, 1.098e-8, 9.59e-8};
inline constexpr std::array<double, kBoundedOrders> kSpread{5.2e-12, 2.14e-11, 2.0e-10, 1.72e-9};
// The error shapes, bounded at a few corners. w is symmetric about ½ and v = (x − ½)·w antisymmetric,
// so that α·w + β·x·w = (α + β/2)·w + β·v, and on the grid x = k/kGrid, mirrored about ½, the largest
// |A·w⁽ʲ⁾ + B·v⁽ʲ⁾| is the largest |A|·|w⁽ʲ⁾| + |B|·|v⁽ʲ⁾| over its left half. That is a linear function
// of the points (|w⁽ʲ⁾|, |v⁽ʲ⁾|) with non-negative weights, so its largest value is at a corner of their
// convex hull facing the positive quadrant: a handful of the grid's points. Between grid points |g|
// exceeds the larger end value by at most (1/kGrid)²/8 · sup|g″| (linear interpolation's error), with
// sup|w⁽ʲ⁺²⁾| and sup|v⁽ʲ⁺²⁾| from Bernstein coefficients in degree kElevated; the grid values' own
// rounding is added to that allowance.
inline constexpr int kShapeDegree = 11;
inline constexpr int kGrid = 32;
inline constexpr int kHalfGrid = kGrid / 2;
inline constexpr int kElevated = 40;
inline constexpr int kCorners = 6;  // the most any order has; the others repeat their last
// A point the corner search left out lies below their hull by at most its comparisons' rounding: the
// largest value over the corners, raised by this share, is at least that over all the points
// (checked at compile time below).
inline constexpr double kCornerMargin = 1e-12;
// A piece's shape term: the products and sums at a corner and in the allowance, each rounded once.
inline constexpr double kCornerOperations = 8.0;
using PowerCoefficients = std::array<double, kShapeDegree + 1>;

// w = x⁵(x − 1)⁵/10! = Σ C(5, i)·(−1)^(5−i)·x^(5+i)/10!, and (x − ½)·w.
constexpr std::array<PowerCoefficients, 2> shape_polynomials() {
  std::array<PowerCoefficients, 2> power{};
  for (int i = 0; i <= 5; ++i) {
    const double c = binomial(5, i) * ((5 - i) % 2 == 0 ? 1.0 : -1.0) / factorial(10);
    power[0][size_t(5 + i)] = c;
    power[1][size_t(6 + i)] += c;
    power[1][size_t(5 + i)] -= c / 2.0;
  }
  return power;
}

/// The j-th derivatives of the two shapes: the corners (|w⁽ʲ⁾|, |v⁽ʲ⁾|) and, per unit weight, what
/// lies between grid points.
struct ShapeCorners {
  std::array<double, kCorners> symmetric{}, antisymmetric{};
  double symmetric_allowance = 0.0, antisymmetric_allowance = 0.0;

  [[nodiscard]] constexpr double largest(double a, double b) const {
    double m = 0.0;
    for (size_t k = 0; k < size_t(kCorners); ++k) m = std::max(m, a * symmetric[k] + b * antisymmetric[k]);
    return m;
  }
};
using Shapes = std::array<ShapeCorners, kBoundedOrders>;
using ShapePoints = std::array<std::array<double, kHalfGrid + 1>, 2>;

// Corners from the largest |w⁽ʲ⁾| to the largest |v⁽ʲ⁾|: from each, the next is the point that first
// overtakes it as the weight turns from w towards v.
constexpr ShapeCorners corners_of(const ShapePoints& p) {
  auto best = [&](size_t s) {
    size_t at = 0;
    for (size_t k = 1; k <= size_t(kHalfGrid); ++k) {
      if (p[s][k] > p[s][at] || (p[s][k] == p[s][at] && p[1 - s][k] > p[1 - s][at])) at = k;
    }
    return at;
  };
  ShapeCorners out;
  size_t at = best(0);
  const size_t last = best(1);
  for (size_t count = 0;; ++count) {
    if (count == size_t(kCorners)) throw std::length_error("too many shape corners");
    out.symmetric[count] = p[0][at];
    out.antisymmetric[count] = p[1][at];
    if (at == last) {
      for (size_t k = count + 1; k < size_t(kCorners); ++k) {
        out.symmetric[k] = out.symmetric[count];
        out.antisymmetric[k] = out.antisymmetric[count];
      }
      return out;
    }
    size_t next = at;
    double turn = 0.0;
    for (size_t k = 0; k <= size_t(kHalfGrid); ++k) {
      if (!(p[1][k] > p[1][at])) continue;
      const double t = (p[0][at] - p[0][k]) / (p[1][k] - p[1][at]);
      if (next == at || t < turn || (t == turn && p[1][k] > p[1][next])) {
        next = k;
        turn = t;
      }
    }
    at = next;
  }
}

// Whether every grid point's value stays within the margin of the corners' largest, in the directions
// where a point can come closest: along each axis and across each edge between corners.
constexpr bool corners_cover(const ShapePoints& p, const ShapeCorners& c) {
  std::array<std::array<double, 2>, kCorners + 1> directions{};
  directions[0] = {1.0, 0.0};
  for (size_t k = 0; k + 1 < size_t(kCorners); ++k)
    directions[k + 1] = {c.antisymmetric[k + 1] - c.antisymmetric[k], c.symmetric[k] - c.symmetric[k + 1]};
  directions[size_t(kCorners)] = {0.0, 1.0};
  for (const auto& d : directions) {
    const double top = c.largest(d[0], d[1]) * (1.0 + kCornerMargin);
    for (size_t k = 0; k <= size_t(kHalfGrid); ++k) {
      if (d[0] * p[0][k] + d[1] * p[1][k] > top) return false;
    }
  }
  return true;
}

constexpr Shapes error_shapes() {
  Shapes out;
  const auto power = shape_polynomials();
  constexpr double kBetweenGridPoints = 1.0 / (8.0 * kGrid * kGrid);
  for (int j = 0; j < kBoundedOrders; ++j) {
    ShapePoints points{};
    std::array<double, 2> allowance{};
    for (size_t s = 0; s < 2; ++s) {
      const PowerCoefficients d = power_derivative(power[s], j);
      double size = 0.0;  // Σ|dᵢ|: Horner's rounding on [0, 1] is within that many unit roundoffs
      for (const double c : d) size += magnitude_of(c);
      for (int k = 0; k <= kHalfGrid; ++k) {
        const double x = double(k) / kGrid;
        double y = 0.0;
        for (int i = kShapeDegree; i >= 0; --i) y = y * x + d[size_t(i)];
        points[s][size_t(k)] = magnitude_of(y);
      }
      allowance[s] = kBetweenGridPoints * power_form_bound(power_derivative(d, 2), kElevated) +
                     kRoundingPerOperation * kEpsilon * double(2 * kShapeDegree) * size;
    }
    ShapeCorners& c = out[size_t(j)];
    c = corners_of(points);
    if (!corners_cover(points, c)) throw std::logic_error("shape corners miss a grid point");
    c.symmetric_allowance = allowance[0];
    c.antisymmetric_allowance = allowance[1];
  }
  return out;
}

inline constexpr Shapes kShapes = error_shapes();

inline constexpr std::array<double, BernsteinJet::kMaxOrders> kInverseFactorials = [] {
  std::array<double, BernsteinJet::kMaxOrders> out{};
  for (int k = 0; k < BernsteinJet::kMaxOrders; ++k) out[size_t(k)] = 1.0 / factorial(k);
  return out;
}();

// p⁽ᵏ⁾ = dᵏ⁻¹v/dtᵏ⁻¹ = N_{k−1}/t′^(2k−3): the recursion runs to N₁₁, for p⁽¹²⁾.
inline constexpr int kLastNumerator = 11;

/// A polynomial Σ sᵢ·wⁱ(1 − w)ⁿ⁻ⁱ on [0, 1]: the Bernstein form with its binomials folded into the
/// coefficients (sᵢ = bᵢ·C(n, i)), where a product is a convolution and the derivative is
/// Σ ((i + 1)·sᵢ₊₁ − (n − i)·sᵢ)·wⁱ(1 − w)ⁿ⁻¹⁻ⁱ: the once-per-ramp recursion to N₁₁, in `Real`, up to
/// degree `Capacity` (which sets what each copy costs).
template <class Real, int Capacity>
class ScaledPolynomial {
 public:
  explicit ScaledPolynomial(const BernsteinPolynomial& p) : degree_(fitting(p.degree())) {
    const auto c = BernsteinPolynomial::binomials(degree_);
    for (size_t i = 0; i <= size_t(degree_); ++i) s_[i] = Real(p.coefficients()[i]) * Real(c[i]);
  }
  [[nodiscard]] int degree() const { return degree_; }
  [[nodiscard]] ScaledPolynomial derivative() const {
    ScaledPolynomial d(degree_ - 1);
    const auto n = size_t(degree_);
    for (size_t i = 0; i < n; ++i) d.s_[i] = Real(i + 1) * s_[i + 1] - Real(n - i) * s_[i];
    return d;
  }
  /// a·b − f·c·d, where a·b and c·d have the same degree: both products accumulated in one pass
  /// each, the longer operands (a, c) innermost, contiguous, so that the loops vectorize.
  static ScaledPolynomial product_difference(const ScaledPolynomial& a, const ScaledPolynomial& b, double f,
                                             const ScaledPolynomial& c, const ScaledPolynomial& d) {
    ScaledPolynomial p(a.degree_ + b.degree_);
    auto accumulate = [&p](const ScaledPolynomial& inner, const ScaledPolynomial& outer, Real scale) {
      for (size_t i = 0; i <= size_t(outer.degree_); ++i) {
        const Real factor = scale * outer.s_[i];
        for (size_t j = 0; j <= size_t(inner.degree_); ++j) p.s_[i + j] += factor * inner.s_[j];
      }
    };
    accumulate(a, b, Real(1));
    accumulate(c, d, -Real(f));
    return p;
  }
  /// Largest |bᵢ|.
  [[nodiscard]] double max_abs() const {
    const auto c = BernsteinPolynomial::binomials(degree_);
    double m = 0.0;
    for (size_t i = 0; i <= size_t(degree_); ++i) m = std::max(m, double(std::abs(s_[i])) / c[i]);
    return m;
  }
  /// As an ordinary Bernstein polynomial in double.
  [[nodiscard]] BernsteinPolynomial unscaled() const {
    const auto c = BernsteinPolynomial::binomials(degree_);
    std::array<double, BernsteinPolynomial::kMaxDegree + 1> b;
    for (size_t i = 0; i <= size_t(degree_); ++i) b[i] = double(s_[i] / Real(c[i]));
    return BernsteinPolynomial({b.data(), size_t(degree_) + 1});
  }

 private:
  static int fitting(int degree) {
    if (degree > Capacity) throw std::length_error("scaled polynomial degree too high");
    return degree;
  }
  explicit ScaledPolynomial(int degree) : degree_(fitting(degree)) {
    std::fill_n(s_.begin(), degree + 1, Real(0));
  }
  std::array<Real, Capacity + 1> s_;
  int degree_ = 0;
};

// The recursion's rounding, amplified by every derivative, decides high-degree ramps' short pieces:
// from this ramp degree on it runs in long double. Below it N₁₁ has degree at most 11·7 − 21 = 56.
inline constexpr int kExtendedPrecisionDegree = 9;
inline constexpr int kLowDegreeCapacity = 11 * (kExtendedPrecisionDegree - 2) - 21;

/// N₉ and N₁₁ of a ramp, with bounds on their coefficients' rounding.
struct HighNumerators {
  BernsteinPolynomial tenth, twelfth;
  double tenth_error = 0.0, twelfth_error = 0.0;
};

template <class Real, int Capacity>
HighNumerators high_numerators(const BernsteinPolynomial& time_slope,
                               const BernsteinPolynomial& velocity_slope) {
  const BernsteinPolynomial curvature = time_slope.derivative();
  const double t1 = time_slope.max_abs_coefficient(), t2 = curvature.max_abs_coefficient();
  const double unit = double(std::numeric_limits<Real>::epsilon());
  using Scaled = ScaledPolynomial<Real, Capacity>;
  const Scaled t_slope(time_slope), t_curvature(curvature);
  Scaled n(velocity_slope);
  HighNumerators out;
  double error = 0.0;  // ≥ |computed − exact| for every (unscaled) coefficient of N_k
  for (int k = 1; k < kLastNumerator; ++k) {
    if (k == kLastNumerator - 2) {
      out.tenth = n.unscaled();
      out.tenth_error = error + 4.0 * kEpsilon * out.tenth.max_abs_coefficient();  // and its conversion
    }
    const Scaled slope = n.derivative();
    const double weight = 2.0 * k - 1.0;
    const Scaled next = Scaled::product_difference(slope, t_slope, weight, n, t_curvature);
    const double size = slope.max_abs() * t1 + weight * n.max_abs() * t2;
    error = (2.0 * n.degree() * t1 + weight * t2) * error +
            kRoundingPerOperation * unit * double(next.degree() + 2) * size;
    n = next;
  }
  out.twelfth = n.unscaled();
  out.twelfth_error = error + 4.0 * kEpsilon * out.twelfth.max_abs_coefficient();
  return out;
}

/// The interpolation error of a piece from the ramp's high derivatives (docs/method.md §16). With
/// D = (1/t′)·d/du, dᵏv/dtᵏ = N_k/t′^(2k−1), where N₁ = v′ and N_{k+1} = N_k′·t′ − (2k−1)·N_k·t″, so
/// p⁽¹⁰⁾ = N₉/t′¹⁷, p⁽¹¹⁾ = N₁₀/t′¹⁹ and p⁽¹²⁾ = N₁₁/t′²¹. N₉ and N₁₁ are built once per ramp. At a
/// piece's middle N₉, N₉′, t′ and t″ come from fast evaluations, and N₁₀ = N₉′t′ − 17·N₉t″ from them.
/// Over the piece, |N₁₁| is bounded by its Taylor expansion about the middle and t′ from below by its
/// own, each last term bounded over the whole ramp.
class InterpolationBound {
  // N₉ is needed with its first derivative only, t with two. N₁₁ is bounded by its Taylor expansion
  // about a piece's middle, whose last term is bounded over the whole ramp: N₁₁ grows fast with each
  // derivative, so the expansion takes seven of them before that term.
  static constexpr int kValueAndSlope = 2;
  static constexpr int kValueSlopeCurvature = 3;
  static constexpr int kTwelfthOrders = BernsteinJet::kMaxOrders;

 public:
  InterpolationBound() = default;
  /// For the ramp whose time is `time` (t(u)) and whose dv/du is `velocity_slope`.
  InterpolationBound(const BernsteinPolynomial& time, const BernsteinPolynomial& velocity_slope,
                     double min_time_slope)
      : time_(time, kValueSlopeCurvature), min_slope_(min_time_slope) {
    const BernsteinPolynomial time_slope = time.derivative(), curvature = time_slope.derivative();
    const double t1 = time_slope.max_abs_coefficient(), t2 = curvature.max_abs_coefficient();
    const HighNumerators high =
        time_slope.degree() + 1 >= kExtendedPrecisionDegree
            ? high_numerators<long double, BernsteinPolynomial::kMaxDegree>(time_slope, velocity_slope)
            : high_numerators<double, kLowDegreeCapacity>(time_slope, velocity_slope);
    tenth_ = BernsteinJet(high.tenth, kValueAndSlope);
    tenth_error_ = jet_errors(tenth_, high.tenth_error, kValueAndSlope).first;
    twelfth_ = BernsteinJet(high.twelfth, kTwelfthOrders);
    const auto [errors, top] = jet_errors(twelfth_, high.twelfth_error, kTwelfthOrders);
    twelfth_error_ = errors;
    twelfth_top_ = top / factorial(kTwelfthOrders);
    twelfth_sup_ = twelfth_.derivative_bound(0) + high.twelfth_error;
    const double slope_evaluation = rounding(double(time_slope.degree() + 4));
    slope_quadratic_ = (1.0 + slope_evaluation) * curvature.derivative().max_abs_coefficient() / 2.0;
    slope_rounding_ = slope_evaluation * (t1 + t2);
  }

  /// ≤ min t′ within r of the parameter where t′ and t″ are `slope` and `curvature`, and at least the
  /// ramp's min t′.
  [[nodiscard]] double slope_floor(double r, double slope, double curvature) const {
    return std::max(min_slope_, slope - r * (std::abs(curvature) + r * slope_quadratic_) - slope_rounding_);
  }

  /// Bounds on the interpolation error of the piece over parameters [lo, hi], which starts at time
  /// `start` and lasts h: fixed terms plus terms proportional to a bound
  /// on |N₁₁| over the piece, which twelfth_bound() gives and which costs the most, so that a piece
  /// the fixed terms already fail needs none.
  struct PieceBound {
    std::array<double, kBoundedOrders> fixed{}, per_twelfth{};
    /// The exact-data terms alone (w·(α + β·x)), which shrink like h^(10−j) as the piece does: what
    /// decides how many halvings a failing piece needs.
    std::array<double, kBoundedOrders> leading{};

    [[nodiscard]] RampErrorBound with_twelfth(double twelfth) const {
      return {fixed[0] + per_twelfth[0] * twelfth, fixed[1] + per_twelfth[1] * twelfth,
              fixed[2] + per_twelfth[2] * twelfth, fixed[3] + per_twelfth[3] * twelfth};
    }
  };
  [[nodiscard]] PieceBound on_piece(double lo, double hi, double start, double h) const {
    const double r = 0.5 * (hi - lo), m = 0.5 * (lo + hi);
    const BernsteinJet::Point middle = BernsteinJet::point(m);
    const BernsteinJet::Values n = tenth_.at(middle), t = time_.at(middle);
    // The middle parameter's local time, and t′ and t″ there.
    const double inverse_h = 1.0 / h;
    const double x0 = (t[0] - start) * inverse_h, t_1 = t[1], t_2 = t[2];
    const double floor = slope_floor(r, t_1, t_2);
    // N₁₀ at the middle, and what the rounding of N₉'s coefficients and values leaves in it.
    const double n10 = n[1] * t_1 - 17.0 * n[0] * t_2;
    const double e0 = tenth_error_[0], e1 = tenth_error_[1];
    const double e10 = e1 * std::abs(t_1) + 17.0 * e0 * std::abs(t_2) +
                       rounding(4.0) * (std::abs(n[1] * t_1) + 17.0 * std::abs(n[0] * t_2));
    // In local-time units: F₀ = h¹⁰·p⁽¹⁰⁾, F₁ = h¹¹·p⁽¹¹⁾ at the middle, and F₂ ≥ h¹²·|p⁽¹²⁾| over the
    // piece per unit of the bound on |N₁₁|.
    const double h2 = h * h, h4 = h2 * h2, h10 = h4 * h4 * h2;
    // Powers of reciprocals: one division each.
    const double per_t1 = 1.0 / t_1;
    const double per_t17 = integer_power(per_t1, 17), per_t19 = per_t17 * (per_t1 * per_t1);
    const double f0 = h10 * n[0] * per_t17, f1 = h10 * h * n10 * per_t19;
    constexpr double kPowerRounding = 48.0;  // the powers' and quotients' roundings, generously
    const double f0_error = h10 * (e0 + rounding(kPowerRounding) * std::abs(n[0])) * per_t17;
    const double f1_error = h10 * h * (e10 + rounding(kPowerRounding) * std::abs(n10)) * per_t19;
    const double f2 = (1.0 + rounding(kPowerRounding)) * h10 * h2 * integer_power(1.0 / floor, 21);
    constexpr double kEleventh = 1.0 / 11.0;
    const double alpha = f0 + f1 * (5.0 * kEleventh - x0), beta = f1 * kEleventh;
    const double alpha_error = f0_error + f1_error * std::abs(5.0 * kEleventh - x0),
                 beta_error = f1_error * kEleventh;
    const double off_middle = (x0 - 0.5) * (x0 - 0.5);
    PieceBound out;
    double per_h = 1.0;
    const double symmetric = std::abs(alpha + 0.5 * beta), antisymmetric = std::abs(beta);
    for (size_t j = 0; j < size_t(kBoundedOrders); ++j) {
      const ShapeCorners& corners = kShapes[j];
      const double shape = corners.largest(symmetric, antisymmetric) +
                           symmetric * corners.symmetric_allowance +
                           antisymmetric * corners.antisymmetric_allowance;
      // The shapes' sups: kPeano[j] for w⁽ʲ⁾, and at most kPeano[j] + j·kPeano[j − 1] for (x·w)⁽ʲ⁾.
      const double b_size = kPeano[j] + (j > 0 ? double(j) * kPeano[j - 1] : 0.0);
      out.leading[j] = shape * per_h;
      out.fixed[j] = ((1.0 + kCornerMargin + rounding(kCornerOperations)) * shape + alpha_error * kPeano[j] +
                      beta_error * b_size) *
                     per_h;
      out.per_twelfth[j] = f2 * (kSpread[j] + off_middle * kPeano[j]) * per_h;
      per_h *= inverse_h;
    }
    return out;
  }

  /// The ramp's time t(u), with t′ and t″.
  [[nodiscard]] const BernsteinJet& time() const { return time_; }
  /// ≥ sup |N₁₁| over the whole ramp (its largest Bernstein coefficient): enough for most pieces.
  [[nodiscard]] double twelfth_sup() const { return twelfth_sup_; }
  /// ≥ sup |N₁₁| over [lo, hi]: its Taylor expansion about the middle, the last term over the ramp.
  [[nodiscard]] double twelfth_bound(double lo, double hi) const {
    const double r = 0.5 * (hi - lo);
    const BernsteinJet::Values n11 = twelfth_.at(0.5 * (lo + hi));
    double bound = twelfth_top_;
    for (size_t k = size_t(kTwelfthOrders); k-- > 0;)
      bound = (std::abs(n11[k]) + twelfth_error_[k]) * kInverseFactorials[k] + r * bound;
    return bound;
  }

 private:
  // For a polynomial whose coefficients are within `error` of the exact ones, prepared as `jet`:
  // bounds on the rounding of the jet's values wherever they are evaluated, and a bound on the exact
  // polynomial's next derivative over the whole ramp. A derivative's coefficient error is at most 2n
  // times its polynomial's.
  static std::pair<BernsteinJet::Values, double> jet_errors(const BernsteinJet& jet, double error,
                                                            int orders) {
    const double evaluation = rounding(double(jet.degree() + 4));
    const double spread = 2.0 * jet.degree();
    BernsteinJet::Values errors{};
    for (int k = 0; k < orders; ++k, error *= spread)
      errors[size_t(k)] = error + evaluation * jet.derivative_bound(k);
    return {errors, jet.derivative_bound(orders) + error};
  }

  BernsteinJet tenth_, twelfth_, time_;
  BernsteinJet::Values tenth_error_{}, twelfth_error_{};
  double twelfth_top_ = 0.0;  // ≥ max |N₁₁⁽ᵏ⁾|/k! over the ramp, k = kTwelfthOrders
  double twelfth_sup_ = 0.0;  // ≥ max |N₁₁| over the ramp
  double min_slope_ = 0.0;
  double slope_quadratic_ = 0.0;  // max |t‴|/2 over the ramp
  double slope_rounding_ = 0.0;
};

}  // namespace takt::detail
