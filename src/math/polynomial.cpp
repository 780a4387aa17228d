#include "takt/math/polynomial.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace takt {

Polynomial::Polynomial(std::span<const double> coefficients) {
  assert(!coefficients.empty() && coefficients.size() <= size_t(kMaxDegree) + 1);
  std::copy(coefficients.begin(), coefficients.end(), c_.begin());
  degree_ = int(coefficients.size()) - 1;
}

Polynomial Polynomial::from_bernstein(std::span<const double> control_values, double center) {
  // uⁱ(1−u)ⁿ⁻ⁱ = (c + x)ⁱ·(d − x)ⁿ⁻ⁱ with d = 1 − c, expanded term by term.
  const int n = int(control_values.size()) - 1;
  assert(n >= 0 && n <= kMaxDegree);
  const double c = center;
  const double d = 1.0 - center;
  auto power = [](double a, double sign, int k) {  // coefficients of (a + sign·x)ᵏ
    std::vector<double> r(size_t(k) + 1);
    double binom = 1.0;
    for (int m = 0; m <= k; ++m) {
      r[size_t(m)] = binom * std::pow(a, k - m) * std::pow(sign, m);
      binom = binom * double(k - m) / double(m + 1);
    }
    return r;
  };
  Polynomial p;
  p.degree_ = n;
  double binom_n_i = 1.0;
  for (int i = 0; i <= n; ++i) {
    const auto left = power(c, 1.0, i);
    const auto right = power(d, -1.0, n - i);
    const double weight = binom_n_i * control_values[size_t(i)];
    for (size_t a = 0; a < left.size(); ++a) {
      for (size_t b = 0; b < right.size(); ++b) p.c_[a + b] += weight * left[a] * right[b];
    }
    binom_n_i = binom_n_i * double(n - i) / double(i + 1);
  }
  return p;
}

Polynomial Polynomial::derivative() const {
  Polynomial d;
  d.degree_ = std::max(degree_ - 1, 0);
  for (int k = 1; k <= degree_; ++k) d.c_[k - 1] = double(k) * c_[k];
  return d;
}

Polynomial Polynomial::integral() const {
  assert(degree_ < kMaxDegree);
  Polynomial p;
  p.degree_ = degree_ + 1;
  for (int k = 0; k <= degree_; ++k) p.c_[k + 1] = c_[k] / double(k + 1);
  return p;
}

Polynomial operator+(const Polynomial& a, const Polynomial& b) {
  Polynomial r;
  r.degree_ = std::max(a.degree_, b.degree_);
  for (int k = 0; k <= r.degree_; ++k) r.c_[k] = a.coefficient(k) + b.coefficient(k);
  return r;
}

Polynomial operator-(const Polynomial& a, const Polynomial& b) {
  return a + (-1.0) * b;
}

Polynomial operator*(double s, const Polynomial& a) {
  Polynomial r = a;
  for (int k = 0; k <= r.degree_; ++k) r.c_[k] *= s;
  return r;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  assert(a.degree_ + b.degree_ <= Polynomial::kMaxDegree);
  Polynomial r;
  r.degree_ = a.degree_ + b.degree_;
  for (int i = 0; i <= a.degree_; ++i) {
    for (int j = 0; j <= b.degree_; ++j) r.c_[i + j] += a.c_[i] * b.c_[j];
  }
  return r;
}

}  // namespace takt
