#pragma once

#include <algorithm>
#include <array>
#include <span>
#include <vector>

namespace takt {

/// A real polynomial on [0, 1] in the Bernstein basis, Σ bᵢ·C(n,i)·wⁱ·(1−w)ⁿ⁻ⁱ, with a fixed
/// capacity (docs/method.md §16). Its coefficients bound it: min bᵢ ≤ f(w) ≤ max bᵢ on [0, 1], which
/// is what makes the basis the tool for certified error bounds. Every operation here combines
/// coefficients with positive weights, so rounding stays relative to the coefficients' size.
class BernsteinPolynomial {
 public:
  /// Highest degree takt needs: N₁₁ of a compiled degree-15 ramp (docs/method.md §16), 11·15 − 21 = 144.
  static constexpr int kMaxDegree = 144;

  /// The zero polynomial (degree 0).
  BernsteinPolynomial() { b_[0] = 0.0; }
  BernsteinPolynomial(const BernsteinPolynomial& other) : degree_(other.degree_) { copy_from(other); }
  BernsteinPolynomial& operator=(const BernsteinPolynomial& other) {
    degree_ = other.degree_;
    copy_from(other);
    return *this;
  }
  /// From the coefficients b₀ … bₙ.
  explicit BernsteinPolynomial(std::span<const double> coefficients);
  /// The constant c (degree 0).
  static BernsteinPolynomial constant(double c);

  /// C(n, 0) … C(n, n) for n ≤ kMaxDegree: exact up to n = 56, within a few ulps beyond.
  static std::span<const double> binomials(int n);

  [[nodiscard]] int degree() const { return degree_; }
  [[nodiscard]] std::span<const double> coefficients() const { return {b_.data(), size_t(degree_) + 1}; }

  /// Value at w by de Casteljau's algorithm.
  [[nodiscard]] double operator()(double w) const;
  /// Value at w ∈ [0, 1] in O(degree): Horner's rule in w/(1−w) below ½ (in (1−w)/w above), scaled
  /// by (1−w)ⁿ (by wⁿ). Its terms are the Bernstein terms, so its rounding stays within
  /// (2n + 2) unit roundoffs of max |bᵢ|, as de Casteljau's does, in O(n) where de Casteljau's is O(n²).
  [[nodiscard]] double value_by_horner(double w) const;
  /// The same polynomial on [lo, hi] ⊂ [0, 1], as a polynomial in w ∈ [0, 1] (u = lo + (hi − lo)·w).
  [[nodiscard]] BernsteinPolynomial restricted(double lo, double hi) const;
  [[nodiscard]] BernsteinPolynomial derivative() const;
  /// The antiderivative that vanishes at w = 0 (degree + 1).
  [[nodiscard]] BernsteinPolynomial antiderivative() const;
  /// ∫₀¹ f(w) dw: the mean of the coefficients.
  [[nodiscard]] double integral() const;
  /// The same polynomial written with degree `degree` ≥ degree().
  [[nodiscard]] BernsteinPolynomial elevated(int degree) const;

  [[nodiscard]] double max_abs_coefficient() const;  ///< ≥ max |f| on [0, 1]
  [[nodiscard]] double min_coefficient() const;      ///< ≤ min f on [0, 1]

  friend BernsteinPolynomial operator*(const BernsteinPolynomial& a, const BernsteinPolynomial& b);
  friend BernsteinPolynomial operator-(const BernsteinPolynomial& a, const BernsteinPolynomial& b);
  friend BernsteinPolynomial operator+(const BernsteinPolynomial& a, double c);
  friend BernsteinPolynomial operator*(double s, const BernsteinPolynomial& a);

 private:
  void copy_from(const BernsteinPolynomial& other) { std::copy_n(other.b_.begin(), degree_ + 1, b_.begin()); }

  // Only b_[0 … degree_] is ever read: the rest stays uninitialized, so that the many temporaries
  // of a certificate cost what their degree needs, not the capacity.
  std::array<double, kMaxDegree + 1> b_;
  int degree_ = 0;
};

/// A Bernstein polynomial prepared for evaluating its value and first few derivatives at many points
/// (docs/method.md §16). Each is a sum of binomial-scaled coefficients times powers of w/(1−w) below ½
/// (of (1−w)/w above), scaled by (1−w)ⁿ (by wⁿ), summed as four interleaved sums in the fourth power:
/// chains a quarter as long as Horner's. The terms are the Bernstein terms, so the rounding of each
/// stays within (n + 4) unit roundoffs of its polynomial's largest coefficient.
class BernsteinJet {
 public:
  static constexpr int kMaxOrders = 8;
  /// The value, then the derivatives in order.
  using Values = std::array<double, kMaxOrders>;

  /// What evaluating any jet at w needs of w alone, so that jets evaluated at one point share it
  /// (and its division).
  struct Point {
    bool low = true;     // w ≤ ½
    double base = 1.0;   // 1 − w below ½, w above
    double ratio = 0.0;  // w/(1 − w) below ½, (1 − w)/w above
  };
  [[nodiscard]] static Point point(double w) {
    const bool low = w <= 0.5;
    const double base = low ? 1.0 - w : w;
    return {low, base, (low ? w : 1.0 - w) / base};
  }

  BernsteinJet() = default;
  /// Prepares the value and the first `orders` − 1 derivatives (1 ≤ orders ≤ kMaxOrders); the
  /// others, and those beyond the degree of `p`, evaluate to 0.
  BernsteinJet(const BernsteinPolynomial& p, int orders);
  [[nodiscard]] int degree() const { return degree_; }
  [[nodiscard]] Values at(const Point& w) const;
  [[nodiscard]] Values at(double w) const { return at(point(w)); }
  /// The value alone: at(w)[0].
  [[nodiscard]] double value(const Point& w) const;
  [[nodiscard]] double value(double w) const { return value(point(w)); }
  /// The largest |Bernstein coefficient| of the k-th derivative (0 ≤ k ≤ orders, one past the
  /// prepared ones): a bound on |p⁽ᵏ⁾| over [0, 1], up to the coefficients' own rounding.
  [[nodiscard]] double derivative_bound(int k) const { return derivative_bounds_[size_t(k)]; }

 private:
  int degree_ = 0;
  int orders_ = 0;
  size_t stride_ = 0;  // degree + 4: room for the sums' four-wide steps past the degree, kept zero
  Values falling_{};   // n!/(n − k)!, the k-th derivative's factor
  std::array<double, kMaxOrders + 1> derivative_bounds_{};
  // Per order k, the binomial-scaled k-th forward differences of the coefficients (the derivative
  // divided by n!/(n − k)!), in ascending order (for w ≤ ½), then all orders again in descending
  // order: one allocation.
  std::vector<double> sums_;

  /// The sums for w's side of ½: ascending below, descending above.
  [[nodiscard]] const double* sums_for(const Point& w) const {
    return sums_.data() + (w.low ? 0 : size_t(orders_) * stride_);
  }
};

}  // namespace takt
