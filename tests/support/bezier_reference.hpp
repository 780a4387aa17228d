#pragma once

// An independent evaluation of Bezier ramps for tests: control points built from the ratios as
// docs/method.md §1 states them, curves and derivatives by de Casteljau on the hodographs (no power basis).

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
