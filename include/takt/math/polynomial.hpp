#pragma once

#include <array>
#include <span>

namespace takt {

/// A real polynomial in the power basis with a fixed capacity, so that profiles built from it are
/// plain values that never allocate.
class Polynomial {
 public:
  /// Highest degree any polynomial of takt needs: the peak-jerk condition of a degree-15 ramp has
  /// degree 3·15 − 5 = 40.
  static constexpr int kMaxDegree = 47;

  Polynomial() = default;
  /// From coefficients c0, c1, … of 1, x, x², …
  explicit Polynomial(std::span<const double> coefficients);
  /// The power-basis form of a Bezier function Σ bᵢ·C(n,i)·uⁱ·(1−u)ⁿ⁻ⁱ (n = size − 1) in the
  /// variable x = u − center. Expanding about the middle of [0, 1] keeps the coefficients small:
  /// about u = 0 they grow like binomials and their cancellation costs digits at high degree.
  static Polynomial from_bernstein(std::span<const double> control_values, double center = 0.0);

  [[nodiscard]] int degree() const { return degree_; }
  [[nodiscard]] double coefficient(int k) const { return k <= degree_ ? c_[k] : 0.0; }
  [[nodiscard]] std::span<const double> coefficients() const { return {c_.data(), size_t(degree_) + 1}; }

  /// Value at x by Horner's rule.
  [[nodiscard]] double operator()(double x) const {
    double y = c_[degree_];
    for (int k = degree_ - 1; k >= 0; --k) y = y * x + c_[k];
    return y;
  }

  [[nodiscard]] Polynomial derivative() const;
  /// The antiderivative that vanishes at 0.
  [[nodiscard]] Polynomial integral() const;

  friend Polynomial operator+(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator-(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(double s, const Polynomial& a);

 private:
  std::array<double, kMaxDegree + 1> c_{};
  int degree_ = 0;
};

}  // namespace takt
