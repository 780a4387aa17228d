#pragma once

// A compiled ramp's piece over its parameter range: the restricted slopes and the accurate end data
// the fit and its certificate need (docs/method.md §16). Internal to the profile module.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "hermite_piece.hpp"
#include "takt/math/bernstein.hpp"
#include "takt/profile/bezier_ramp.hpp"

namespace takt::detail {

/// Acceleration, jerk and snap at one end of a piece, with bounds on the rounding of the latter two.
struct EndDerivatives {
  double acceleration = 0.0, jerk = 0.0, snap = 0.0;
  double jerk_rounding = 0.0, snap_rounding = 0.0;
  double per_slope = 0.0;  // 1/t_w there
};

// Weights of ∫₀¹ G·t_w dw over Bernstein coefficients: ∫ B_i^(n+1)·B_j^n =
// C(n+1,i)·C(n,j)/((2n+2)·C(2n+1,i+j)).
using AreaWeights = std::array<std::array<double, BezierRamp::kMaxDegree>, BezierRamp::kMaxDegree + 1>;

inline AreaWeights area_weights(int n) {
  AreaWeights w{};
  const auto outer = BernsteinPolynomial::binomials(n + 1), inner = BernsteinPolynomial::binomials(n),
             product = BernsteinPolynomial::binomials(2 * n + 1);
  for (size_t i = 0; i <= size_t(n) + 1; ++i) {
    for (size_t j = 0; j <= size_t(n); ++j)
      w[i][j] = outer[i] * inner[j] / (double(2 * n + 2) * product[i + j]);
  }
  return w;
}

/// dt/du and dv/du, which have the same degree, side by side: one de Casteljau pass restricts both.
class SlopePair {
 public:
  static constexpr int kCapacity = BezierRamp::kMaxDegree;  // degree ≤ 14: n coefficients

  SlopePair() = default;
  SlopePair(const BernsteinPolynomial& time_slope, const BernsteinPolynomial& velocity_slope)
      : degree_(time_slope.degree()) {
    for (int i = 0; i <= degree_; ++i)
      b_[size_t(i)] = Lanes{time_slope.coefficients()[size_t(i)], velocity_slope.coefficients()[size_t(i)]};
  }
  [[nodiscard]] int degree() const { return degree_; }

  /// du·dt/du and du·dv/du on [lo, hi] (du = hi − lo), as Bernstein coefficients in w ∈ [0, 1]: dt/dw
  /// and dv/dw over a piece. Two de Casteljau splits, as BernsteinPolynomial::restricted makes them.
  /// N is the degree (degree()), fixed so that the splits unroll.
  template <int N>
  void restricted(double lo, double hi, std::array<double, N + 1>& tw, std::array<double, N + 1>& vw) const {
    std::array<Lanes, N + 1> work;
    std::copy_n(b_.begin(), N + 1, work.begin());
    const Lanes left{lo, lo};
    for (int level = 1; level <= N; ++level) {
      for (int i = 0; i + level <= N; ++i) work[size_t(i)] += left * (work[size_t(i) + 1] - work[size_t(i)]);
    }
    const double split = lo < 1.0 ? (hi - lo) / (1.0 - lo) : 1.0;
    const Lanes right{split, split};
    const double du = hi - lo;
    auto put = [&](size_t k) {
      tw[k] = du * work[0][0];
      vw[k] = du * work[0][1];
    };
    put(0);
    for (int level = 1; level <= N; ++level) {
      for (int i = 0; i + level <= N; ++i) work[size_t(i)] += right * (work[size_t(i) + 1] - work[size_t(i)]);
      put(size_t(level));
    }
  }

 private:
  std::array<Lanes, kCapacity> b_{};
  int degree_ = 0;
};

/// The ramp over one piece, from dt/dw and dv/dw as Bernstein polynomials in w ∈ [0, 1] across the
/// piece's parameter range. Every quantity the fit and the certificate need is formed from
/// differences of neighbouring or first coefficients, so it is accurate relative to its own size: a
/// difference of two large values (two positions, two velocities) never enters, and nothing is
/// amplified as pieces get short.
struct PieceFrame {
  double h = 0.0;                  // the piece's duration, ∫t_w
  double per_h = 0.0;              // 1/h, the one division every later use of it shares
  double beyond_slope = 0.0;       // G(1), G = v − v₀ − a₀·E with E = t − t₀
  double beyond_area = 0.0;        // H(1) = ∫ G dt, so that Δp = v₀h + a₀h²/2 + H(1)
  double start_residual = 0.0;     // v_w(0) − a₀·t_w(0): the rounding of a₀
  double rise_acceleration = 0.0;  // a(1) − a(0)
  EndDerivatives start, end;
  // Bounds on the rounding of G(1), H(1) and the rise, from the sizes of the terms they are made of.
  double slope_rounding = 0.0, area_rounding = 0.0, rise_rounding = 0.0;

  /// The frame of a piece whose dt/dw and dv/dw, of degree N (fixed, so that the loops unroll), are
  /// tw and vw.
  template <size_t N>
  static PieceFrame of(const std::array<double, N + 1>& tw, const std::array<double, N + 1>& vw,
                       const AreaWeights& weights) {
    PieceFrame f;
    f.start = end_derivatives<N>(tw, vw, false);
    f.end = end_derivatives<N>(tw, vw, true);
    const double a0 = f.start.acceleration;
    const double tw0 = tw[0], vw0 = vw[0];
    // G′ = (v_w − v_w(0)) − a₀·(t_w − t_w(0)) + (v_w(0) − a₀·t_w(0)), the last a rounding residual
    // taken exactly; G its antiderivative, coefficient by coefficient.
    f.start_residual = std::fma(-a0, tw0, vw0);
    std::array<double, N + 2> g{};
    double g_slope_size = 0.0, g_size = 0.0, sum_tw = 0.0, tw_size = 0.0;
    constexpr double kPerCoefficient = 1.0 / double(N + 1);
    for (size_t i = 0; i <= N; ++i) {
      const double dv = vw[i] - vw0, dt = tw[i] - tw0;
      const double slope = (dv - a0 * dt) + f.start_residual;
      g[i + 1] = g[i] + slope * kPerCoefficient;
      g_slope_size = std::max(g_slope_size, std::abs(dv) + std::abs(a0 * dt));
      g_size = std::max(g_size, std::abs(g[i + 1]));
      sum_tw += tw[i];
      tw_size = std::max(tw_size, std::abs(tw[i]));
    }
    f.h = sum_tw * kPerCoefficient;
    f.per_h = 1.0 / f.h;
    f.beyond_slope = g[N + 1];
    // Σᵢ gᵢ·(Σⱼ wᵢⱼ·t_wⱼ): the inner sums independent of each other, so that no one chain runs
    // through all the terms.
    for (size_t i = 1; i <= N + 1; ++i) {
      double weighted_tw = 0.0;
      for (size_t j = 0; j <= N; ++j) weighted_tw += weights[i][j] * tw[j];
      f.beyond_area += g[i] * weighted_tw;
    }
    // Δa = v_w(1)/t_w(1) − v_w(0)/t_w(0) = (Δv_w·t_w(0) − v_w(0)·Δt_w)/(t_w(0)·t_w(1)).
    const double tw1 = tw[N], rise_vw = vw[N] - vw0, rise_tw = tw1 - tw0;
    const double per_ends = f.start.per_slope * f.end.per_slope;
    f.rise_acceleration = (rise_vw * tw0 - vw0 * rise_tw) * per_ends;

    const double chain = rounding(double(3 * N + kD));
    f.slope_rounding = chain * (g_slope_size + std::abs(f.start_residual));
    f.area_rounding = tw_size * (f.slope_rounding + chain * g_size);
    f.rise_rounding = chain * (std::abs(rise_vw * tw0) + std::abs(vw0 * rise_tw)) * per_ends;
    return f;
  }

  // a = v_w/t_w, j = num/t_w³ with num = v_ww·t_w − v_w·t_ww, and snap = num_w/t_w⁴ − 3·num·t_ww/t_w⁵
  // with num_w = v_www·t_w − v_w·t_www, at w = 0 or 1, from the first or last three coefficients.
  template <size_t N>
  [[nodiscard]] static EndDerivatives end_derivatives(const std::array<double, N + 1>& tw,
                                                      const std::array<double, N + 1>& vw, bool at_end) {
    constexpr size_t n = N;
    auto derivatives = [&](const std::array<double, N + 1>& b) {
      // b(end), b′(end), b″(end) of a Bernstein polynomial of degree n ≥ 2.
      const double d = double(n);
      if (at_end)
        return std::array{b[n], d * (b[n] - b[n - 1]),
                          d * (d - 1.0) * ((b[n] - b[n - 1]) - (b[n - 1] - b[n - 2]))};
      return std::array{b[0], d * (b[1] - b[0]), d * (d - 1.0) * ((b[2] - b[1]) - (b[1] - b[0]))};
    };
    const auto [t1, t2, t3] = derivatives(tw);
    const auto [v1, v2, v3] = derivatives(vw);
    const double num = v2 * t1 - v1 * t2;
    const double num_w = v3 * t1 - v1 * t3;
    // One division: the powers of 1/t_w are products, each a rounding more.
    const double per_t1 = 1.0 / t1, per_cube = per_t1 * per_t1 * per_t1, per_fourth = per_cube * per_t1;
    constexpr double kOperations = 12.0;  // the longest chain: snap's
    const double num_size = std::abs(v2 * t1) + std::abs(v1 * t2);
    const double t2_per_t1 = t2 * per_t1;
    return {v1 * per_t1,
            num * per_cube,
            (num_w - 3.0 * num * t2_per_t1) * per_fourth,
            rounding(kOperations) * num_size * per_cube,
            rounding(kOperations) *
                (std::abs(v3 * t1) + std::abs(v1 * t3) + 3.0 * num_size * std::abs(t2_per_t1)) * per_fourth,
            per_t1};
  }
};

}  // namespace takt::detail
