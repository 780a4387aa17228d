#pragma once

#include <algorithm>
#include <array>
#include <span>

namespace takt {

/// A real polynomial on [0, 1] in the Bernstein basis, Σ bᵢ·C(n,i)·wⁱ·(1−w)ⁿ⁻ⁱ, with a fixed
/// capacity (docs/method.md §16). Its coefficients bound it: min bᵢ ≤ f(w) ≤ max bᵢ on [0, 1], which
/// is what makes the basis the tool for certified error bounds. Every operation here combines
/// coefficients with positive weights, so rounding stays relative to the coefficients' size.
class BernsteinPolynomial {
 public:
  /// Highest degree takt needs: the jerk condition of a compiled degree-15 ramp, 6·15 + 3·14 = 132.
  static constexpr int kMaxDegree = 135;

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

  [[nodiscard]] int degree() const { return degree_; }
  [[nodiscard]] std::span<const double> coefficients() const { return {b_.data(), size_t(degree_) + 1}; }

  /// Value at w by de Casteljau's algorithm.
  [[nodiscard]] double operator()(double w) const;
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

  /// P(x(w)) for P given by its power-basis coefficients p₀, p₁, …: degree (size − 1)·x.degree().
  friend BernsteinPolynomial composed(std::span<const double> power_coefficients,
                                      const BernsteinPolynomial& x);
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

}  // namespace takt
