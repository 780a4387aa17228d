#pragma once

// An independent evaluation of Bezier ramps for tests: control points built from the ratios as
// docs/method.md §1 states them, curves and derivatives by de Casteljau on the hodographs (no power basis).

#include <algorithm>
#include <array>
#include <vector>

namespace takt::test {

struct ReferenceRamp {
  std::vector<double> x;  // control times [s]
  std::vector<double> y;  // control velocities [unit/s]
};

/// Control points of a point-symmetric ramp of degree n = ratios.size() + 2.
inline ReferenceRamp reference_ramp(double x1, double x2, const std::vector<double>& ratios) {
  const int n = int(ratios.size()) + 2;
  ReferenceRamp r{std::vector<double>(size_t(n) + 1), std::vector<double>(size_t(n) + 1)};
  r.x[0] = 0.0;
  r.y[0] = 0.0;
  r.x[size_t(n)] = x1;
  r.y[size_t(n)] = x2;
  r.x[1] = ratios[0] * x1;
  r.y[1] = 0.0;
  for (int i = 2; i <= (n - 1) / 2; ++i) {
    r.x[size_t(i)] = ratios[size_t(2 * i - 3)] * x1;
    r.y[size_t(i)] = ratios[size_t(2 * i - 2)] * x2;
  }
  for (int i = 1; i <= (n - 1) / 2; ++i) {
    r.x[size_t(n - i)] = x1 - r.x[size_t(i)];
    r.y[size_t(n - i)] = x2 - r.y[size_t(i)];
  }
  return r;
}

inline std::vector<double> differences(const std::vector<double>& p) {
  const double n = double(p.size() - 1);
  std::vector<double> d(p.size() - 1);
  for (size_t i = 0; i + 1 < p.size(); ++i) d[i] = n * (p[i + 1] - p[i]);
  return d;
}

inline double de_casteljau(std::vector<double> p, double u) {
  for (size_t level = p.size() - 1; level > 0; --level) {
    for (size_t i = 0; i < level; ++i) p[i] = (1 - u) * p[i] + u * p[i + 1];
  }
  return p[0];
}

struct ReferencePoint {
  double time, velocity, acceleration, jerk;
};

inline ReferencePoint reference_point(const ReferenceRamp& r, double u) {
  const auto dx = differences(r.x);
  const auto dy = differences(r.y);
  const double xp = de_casteljau(dx, u);
  const double yp = de_casteljau(dy, u);
  const double xpp = de_casteljau(differences(dx), u);
  const double ypp = de_casteljau(differences(dy), u);
  return {de_casteljau(r.x, u), de_casteljau(r.y, u), yp / xp, (ypp * xp - yp * xpp) / (xp * xp * xp)};
}

}  // namespace takt::test

namespace takt::test {

/// A ramp held in long double for a reference more precise than any double evaluation: control values,
/// their hodographs, and the position as the Bernstein antiderivative of v·t′.
class PreciseRamp {
 public:
  using Real = long double;
  struct State {
    Real position, velocity, acceleration, jerk;
  };

  explicit PreciseRamp(const ReferenceRamp& r) : x_(r.x.begin(), r.x.end()), y_(r.y.begin(), r.y.end()) {
    dx_ = hodograph(x_);
    dy_ = hodograph(y_);
    ddx_ = hodograph(dx_);
    ddy_ = hodograph(dy_);
    // v·t′ in degree 2n − 1 (products of Bernstein forms weigh C(n,i)·C(n−1,j)/C(2n−1,i+j)), integrated.
    const size_t n = y_.size() - 1, m = dx_.size() - 1;
    std::vector<Real> product(n + m + 1, 0.0L);
    for (size_t i = 0; i <= n; ++i) {
      for (size_t j = 0; j <= m; ++j)
        product[i + j] += choose(n, i) * choose(m, j) / choose(n + m, i + j) * y_[i] * dx_[j];
    }
    position_.assign(product.size() + 1, 0.0L);
    for (size_t k = 0; k < product.size(); ++k)
      position_[k + 1] = position_[k] + product[k] / Real(product.size());
  }

  /// The state at time tau: the parameter from `guess` refined by Newton's method in long double.
  [[nodiscard]] State at_time(double tau, double guess) const {
    Real u = guess;
    // The guess is within rounding of the root: one step squares its error, the second is a margin.
    for (int i = 0; i < 2; ++i) u -= (evaluate(x_, u) - Real(tau)) / evaluate(dx_, u);
    const Real xp = evaluate(dx_, u), yp = evaluate(dy_, u);
    return {evaluate(position_, u), evaluate(y_, u), yp / xp,
            (evaluate(ddy_, u) * xp - yp * evaluate(ddx_, u)) / (xp * xp * xp)};
  }

 private:
  static std::vector<Real> hodograph(const std::vector<Real>& p) {
    std::vector<Real> d(p.size() - 1);
    for (size_t i = 0; i + 1 < p.size(); ++i) d[i] = Real(p.size() - 1) * (p[i + 1] - p[i]);
    return d;
  }
  static Real choose(size_t n, size_t k) {
    Real c = 1.0L;
    for (size_t i = 1; i <= k; ++i) c = c * Real(n - k + i) / Real(i);
    return c;
  }
  // De Casteljau in a fixed buffer (the position of a degree-15 ramp has 31 control values).
  static Real evaluate(const std::vector<Real>& control, Real u) {
    std::array<Real, 32> p{};
    std::copy(control.begin(), control.end(), p.begin());
    for (size_t level = control.size() - 1; level > 0; --level) {
      for (size_t i = 0; i < level; ++i) p[i] += u * (p[i + 1] - p[i]);
    }
    return p[0];
  }

  std::vector<Real> x_, y_, dx_, dy_, ddx_, ddy_, position_;
};

}  // namespace takt::test
