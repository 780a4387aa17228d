#pragma once

#include <algorithm>
#include <array>
#include <span>
#include <stdexcept>

#include "takt/math/polynomial.hpp"

namespace takt {

/// A polynomial of low degree (at most 16) in one unknown, for algebra that builds polynomials step
/// by step: its coefficients are copied at every step, which with a takt::Polynomial's room for 48
/// was most of the cost (the surd algebra of docs/method.md §27 never passes degree 12, a wafer's
/// squared acceleration on a stretch of cubics degree 14). Roots are found on its to_polynomial().
class SmallPolynomial {
 public:
  static constexpr int kMaxDegree = 16;

  SmallPolynomial() = default;
  explicit SmallPolynomial(double c0) { c_[0] = c0; }
  SmallPolynomial(double c0, double c1) : degree_(1) {
    c_[0] = c0;
    c_[1] = c1;
  }

  /// From coefficients c0, c1, … of 1, x, x², … (at most kMaxDegree + 1 of them).
  explicit SmallPolynomial(std::span<const double> coefficients) {
    if (coefficients.size() > std::size_t(kMaxDegree) + 1)
      throw std::length_error("SmallPolynomial: degree above 16");
    std::copy(coefficients.begin(), coefficients.end(), c_.begin());
    degree_ = std::max(0, int(coefficients.size()) - 1);
  }

  [[nodiscard]] bool vanishes() const { return degree_ == 0 && c_[0] == 0.0; }
  [[nodiscard]] int degree() const { return degree_; }
  [[nodiscard]] std::span<const double> coefficients() const { return {c_.data(), std::size_t(degree_) + 1}; }
  /// The value at x (Horner's rule).
  [[nodiscard]] double operator()(double x) const {
    double v = c_[std::size_t(degree_)];
    for (int k = degree_ - 1; k >= 0; --k) v = v * x + c_[std::size_t(k)];
    return v;
  }
  [[nodiscard]] SmallPolynomial derivative() const {
    SmallPolynomial d;
    d.degree_ = std::max(0, degree_ - 1);
    for (int k = 1; k <= degree_; ++k) d.c_[std::size_t(k - 1)] = double(k) * c_[std::size_t(k)];
    return d;
  }
  [[nodiscard]] Polynomial to_polynomial() const {
    return Polynomial(std::span<const double>(c_.data(), std::size_t(degree_) + 1));
  }

  friend SmallPolynomial operator+(const SmallPolynomial& a, const SmallPolynomial& b) {
    if (a.vanishes()) return b;
    if (b.vanishes()) return a;
    SmallPolynomial r;
    r.degree_ = std::max(a.degree_, b.degree_);
    for (int k = 0; k <= r.degree_; ++k) r.c_[k] = a.at(k) + b.at(k);
    return r;
  }
  friend SmallPolynomial operator*(double s, const SmallPolynomial& a) {
    SmallPolynomial r = a;
    for (int k = 0; k <= r.degree_; ++k) r.c_[k] *= s;
    return r;
  }
  friend SmallPolynomial operator-(const SmallPolynomial& a, const SmallPolynomial& b) {
    return a + (-1.0) * b;
  }
  friend SmallPolynomial operator*(const SmallPolynomial& a, const SmallPolynomial& b) {
    if (a.vanishes() || b.vanishes()) return SmallPolynomial{};
    if (a.degree_ + b.degree_ > kMaxDegree) throw std::length_error("SmallPolynomial: degree above 16");
    SmallPolynomial r;
    r.degree_ = a.degree_ + b.degree_;
    for (int i = 0; i <= a.degree_; ++i) {
      for (int j = 0; j <= b.degree_; ++j) r.c_[i + j] += a.c_[i] * b.c_[j];
    }
    return r;
  }
  friend SmallPolynomial operator+(const SmallPolynomial& a, double c) { return a + SmallPolynomial(c); }
  friend SmallPolynomial operator*(const SmallPolynomial& a, double s) { return s * a; }

 private:
  [[nodiscard]] double at(int k) const { return k <= degree_ ? c_[k] : 0.0; }
  std::array<double, kMaxDegree + 1> c_{};
  int degree_ = 0;
};

}  // namespace takt
