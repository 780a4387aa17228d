#include "takt/math/bernstein.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "takt/math/integer_power.hpp"

namespace takt {
namespace {

using Row = std::array<double, BernsteinPolynomial::kMaxDegree + 1>;

// C(n, 0) … C(n, n) for every n up to the capacity, by Pascal's rule: exact up to n = 56, within a
// few ulps beyond (the weights stay positive, which is all the bounds need).
const Row& binomial_row(int n) {
  static const auto table = [] {
    std::vector<Row> rows(BernsteinPolynomial::kMaxDegree + 1);
    for (size_t m = 0; m < rows.size(); ++m) {
      rows[m][0] = rows[m][m] = 1.0;
      for (size_t k = 1; k < m; ++k) rows[m][k] = rows[m - 1][k - 1] + rows[m - 1][k];
    }
    return rows;
  }();
  return table[size_t(n)];
}

void check_degree(int degree) {
  if (degree > BernsteinPolynomial::kMaxDegree)
    throw std::length_error("Bernstein polynomial degree too high");
}

}  // namespace

BernsteinPolynomial::BernsteinPolynomial(std::span<const double> coefficients)
    : degree_(int(coefficients.size()) - 1) {
  check_degree(degree_);
  std::copy(coefficients.begin(), coefficients.end(), b_.begin());
}

std::span<const double> BernsteinPolynomial::binomials(int n) {
  check_degree(n);
  return {binomial_row(n).data(), size_t(n) + 1};
}

BernsteinPolynomial BernsteinPolynomial::constant(double c) {
  return BernsteinPolynomial(std::array{c});
}

double BernsteinPolynomial::operator()(double w) const {
  Row work;
  std::copy_n(b_.begin(), degree_ + 1, work.begin());
  for (int level = degree_; level > 0; --level) {
    for (int i = 0; i < level; ++i) work[size_t(i)] += w * (work[size_t(i) + 1] - work[size_t(i)]);
  }
  return work[0];
}

double BernsteinPolynomial::value_by_horner(double w) const {
  const Row& c = binomial_row(degree_);
  const auto n = size_t(degree_);
  const bool low = w <= 0.5;
  const double base = low ? 1.0 - w : w;
  const double q = low ? w / base : (1.0 - w) / base;
  // Σ sₖqᵏ with sₖ the binomial-scaled coefficient of qᵏ, as its even and odd halves in q²: two
  // chains half as long as one.
  auto scaled = [&](size_t k) {
    const size_t i = low ? k : n - k;
    return b_[i] * c[i];
  };
  const double q2 = q * q;
  double even = 0.0, odd = 0.0;
  for (size_t k = n - n % 2 + 2; k >= 2; k -= 2) even = even * q2 + scaled(k - 2);
  for (size_t k = n + 1 - (n + 1) % 2 + 1; k >= 3; k -= 2) odd = odd * q2 + scaled(k - 2);
  return (even + q * odd) * integer_power(base, int(n));
}

// Two de Casteljau splits: keep the part right of lo, then of that the part left of hi.
BernsteinPolynomial BernsteinPolynomial::restricted(double lo, double hi) const {
  BernsteinPolynomial out = *this;
  const auto n = size_t(degree_);
  if (lo > 0.0) {
    // In place, level by level: index i last changes at level n − i, which is the right part's bᵢ.
    for (size_t level = 1; level <= n; ++level) {
      for (size_t i = 0; i + level <= n; ++i) out.b_[i] += lo * (out.b_[i + 1] - out.b_[i]);
    }
  }
  const double split = lo < 1.0 ? (hi - lo) / (1.0 - lo) : 1.0;
  if (split < 1.0) {
    // The left part's bₖ is the first point of level k.
    Row work;
    std::copy_n(out.b_.begin(), n + 1, work.begin());
    for (size_t level = 1; level <= n; ++level) {
      for (size_t i = 0; i + level <= n; ++i) work[i] += split * (work[i + 1] - work[i]);
      out.b_[level] = work[0];
    }
  }
  return out;
}

BernsteinPolynomial BernsteinPolynomial::derivative() const {
  BernsteinPolynomial out;
  if (degree_ == 0) return out;
  out.degree_ = degree_ - 1;
  for (int i = 0; i < degree_; ++i) out.b_[size_t(i)] = degree_ * (b_[size_t(i) + 1] - b_[size_t(i)]);
  return out;
}

BernsteinPolynomial BernsteinPolynomial::antiderivative() const {
  check_degree(degree_ + 1);
  BernsteinPolynomial out;
  out.degree_ = degree_ + 1;
  for (int i = 0; i <= degree_; ++i)
    out.b_[size_t(i) + 1] = out.b_[size_t(i)] + b_[size_t(i)] / double(degree_ + 1);
  return out;
}

double BernsteinPolynomial::integral() const {
  double sum = 0.0;
  for (const double b : coefficients()) sum += b;
  return sum / double(degree_ + 1);
}

// A product with 1 = Σ C(r,j)·wʲ(1−w)ʳ⁻ʲ written in degree r.
BernsteinPolynomial BernsteinPolynomial::elevated(int degree) const {
  if (degree <= degree_) return *this;
  BernsteinPolynomial one;
  one.degree_ = degree - degree_;
  std::fill_n(one.b_.begin(), one.degree_ + 1, 1.0);
  return *this * one;
}

double BernsteinPolynomial::max_abs_coefficient() const {
  double m = 0.0;
  for (const double b : coefficients()) m = std::max(m, std::abs(b));
  return m;
}

double BernsteinPolynomial::min_coefficient() const {
  const auto c = coefficients();
  return *std::min_element(c.begin(), c.end());
}

// In the scaled basis (coefficient × binomial) a product is a plain convolution.
BernsteinPolynomial operator*(const BernsteinPolynomial& a, const BernsteinPolynomial& b) {
  const int m = a.degree_, n = b.degree_;
  check_degree(m + n);
  const Row &ca = binomial_row(m), &cb = binomial_row(n), &cp = binomial_row(m + n);
  Row sa, sb;
  for (int i = 0; i <= m; ++i) sa[size_t(i)] = a.b_[size_t(i)] * ca[size_t(i)];
  for (int j = 0; j <= n; ++j) sb[size_t(j)] = b.b_[size_t(j)] * cb[size_t(j)];
  BernsteinPolynomial out;
  out.degree_ = m + n;
  std::fill_n(out.b_.begin(), m + n + 1, 0.0);
  // The longer operand innermost: contiguous, so that the loop vectorizes.
  const Row& outer = m < n ? sa : sb;
  const Row& inner = m < n ? sb : sa;
  const int outer_degree = std::min(m, n), inner_degree = std::max(m, n);
  for (int i = 0; i <= outer_degree; ++i) {
    for (int j = 0; j <= inner_degree; ++j) out.b_[size_t(i + j)] += outer[size_t(i)] * inner[size_t(j)];
  }
  for (int k = 0; k <= m + n; ++k) out.b_[size_t(k)] /= cp[size_t(k)];
  return out;
}

BernsteinPolynomial operator-(const BernsteinPolynomial& a, const BernsteinPolynomial& b) {
  const int degree = std::max(a.degree_, b.degree_);
  BernsteinPolynomial out = a.elevated(degree);
  const BernsteinPolynomial e = b.elevated(degree);
  for (int k = 0; k <= degree; ++k) out.b_[size_t(k)] -= e.b_[size_t(k)];
  return out;
}

BernsteinPolynomial operator+(const BernsteinPolynomial& a, double c) {
  BernsteinPolynomial out = a;
  for (int k = 0; k <= a.degree_; ++k) out.b_[size_t(k)] += c;
  return out;
}

BernsteinPolynomial operator*(double s, const BernsteinPolynomial& a) {
  BernsteinPolynomial out = a;
  for (int k = 0; k <= a.degree_; ++k) out.b_[size_t(k)] *= s;
  return out;
}

namespace {

using Pair = double __attribute__((vector_size(16)));

// Σ cᵢqⁱ (i = 0 … n, the array zero beyond n up to a multiple of 4) as four interleaved sums in q⁴,
// held in two pairs: chains a quarter as long as Horner's.
double four_way_sum(const double* c, int n, double q) {
  const double q2 = q * q, q4 = q2 * q2;
  const Pair step{q4, q4};
  Pair low{0.0, 0.0}, high{0.0, 0.0};
  for (int k = n / 4 * 4; k >= 0; k -= 4) {
    low = low * step + Pair{c[k], c[k + 1]};
    high = high * step + Pair{c[k + 2], c[k + 3]};
  }
  return (low[0] + q * low[1]) + q2 * (high[0] + q * high[1]);
}

}  // namespace

BernsteinJet::BernsteinJet(const BernsteinPolynomial& p, int orders)
    : degree_(p.degree()), orders_(std::clamp(orders, 1, kMaxOrders)), stride_(size_t(p.degree()) + 4) {
  const int n = degree_;
  sums_.assign(2 * size_t(orders_) * stride_, 0.0);
  // Forward differences of the coefficients, order by order: Δᵏbᵢ scaled by its binomial.
  Row difference;
  std::copy(p.coefficients().begin(), p.coefficients().end(), difference.begin());
  double falling = 1.0;
  for (int order = 0; order <= orders_ && order <= n; ++order) {
    const int d = n - order;
    double largest = 0.0;
    for (int i = 0; i <= d; ++i) largest = std::max(largest, std::abs(difference[size_t(i)]));
    derivative_bounds_[size_t(order)] = falling * largest;
    if (order == orders_) break;
    falling_[size_t(order)] = falling;
    falling *= double(d);
    const Row& c = binomial_row(d);
    double* up = sums_.data() + size_t(order) * stride_;
    double* down = up + size_t(orders_) * stride_;
    for (int i = 0; i <= d; ++i) {
      up[i] = difference[size_t(i)] * c[size_t(i)];
      down[d - i] = difference[size_t(i)] * c[size_t(i)];
    }
    for (int i = 0; i < d; ++i) difference[size_t(i)] = difference[size_t(i) + 1] - difference[size_t(i)];
  }
}

double BernsteinJet::value(const Point& w) const {
  return four_way_sum(sums_for(w), degree_, w.ratio) * integer_power(w.base, degree_);
}

BernsteinJet::Values BernsteinJet::at(const Point& w) const {
  const int n = degree_;
  const double base = w.base, q = w.ratio;
  const double* c = sums_for(w);
  // Order k is a sum of degree n − k, times base^(n−k) and n!/(n − k)!; orders beyond n vanish.
  Values out{};
  const int top = std::min(orders_ - 1, n);
  double power = integer_power(base, n - top);
  for (int k = top; k >= 0; --k, power *= base)
    out[size_t(k)] = falling_[size_t(k)] * four_way_sum(c + size_t(k) * stride_, n - k, q) * power;
  return out;
}

}  // namespace takt
