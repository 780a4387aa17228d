#include "takt/profile/compiled_ramp.hpp"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <vector>

#include "takt/math/bernstein.hpp"
#include "takt/math/integer_power.hpp"
#include "takt/math/polynomial.hpp"

namespace takt {
namespace {

constexpr int kD = CompiledRamp::kPieceDegree;
// Derivatives 0 … 4 are matched at each end of a piece.
constexpr int kEnds = (kD + 1) / 2;
constexpr int kBoundedOrders = 4;  // position, velocity, acceleration, jerk
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
// Two doubles side by side (SSE2 on x86-64, NEON on AArch64).
using Lanes = double __attribute__((vector_size(16)));
// Rounding allowances are this many unit roundoffs per operation in the longest chain involved:
// generous against the worst case of the standard bounds, negligible against the tolerances.
constexpr double kRoundingPerOperation = 8.0;
// The interpolant's order: its j-th derivative's error shrinks like h^(10−j). One failing attempt
// skips at most kMaxSkippedLevels halvings, all of them once its error is kMaxSkipExcess times the
// tolerance.
constexpr int kInterpolationOrder = kD + 1;
constexpr int kMaxSkippedLevels = 3;
constexpr double kMaxSkipExcess = 0x1p30;
// Room reserved for the pieces up front: what a ramp of the paper's tables needs.
constexpr size_t kExpectedPieces = 64;
// Parameter values at which the ramp's peak acceleration and jerk are sampled for the tolerances.
constexpr int kPeakSamples = 64;

using Residuals = std::array<double, kEnds>;
using Matrix = std::array<Residuals, kEnds>;

// The end conditions of a piece fix c₀ … c₄ from its start; c₅ … c₉ then solve
// Σᵢ M[k][i]·c₅₊ᵢ = rₖ with M[k][i] = dᵏ/dxᵏ x⁵⁺ⁱ at x = 1. Its inverse, by Gauss–Jordan at compile time.
constexpr Matrix hermite_inverse() {
  Matrix m{}, inv{};
  for (int k = 0; k < kEnds; ++k) {
    for (int i = 0; i < kEnds; ++i) {
      double falling = 1.0;
      for (int f = 0; f < k; ++f) falling *= double(kEnds + i - f);
      m[size_t(k)][size_t(i)] = falling;
    }
    inv[size_t(k)][size_t(k)] = 1.0;
  }
  for (size_t col = 0; col < size_t(kEnds); ++col) {
    const double pivot = m[col][col];
    for (size_t j = 0; j < size_t(kEnds); ++j) {
      m[col][j] /= pivot;
      inv[col][j] /= pivot;
    }
    for (size_t row = 0; row < size_t(kEnds); ++row) {
      if (row == col) continue;
      const double f = m[row][col];
      for (size_t j = 0; j < size_t(kEnds); ++j) {
        m[row][j] -= f * m[col][j];
        inv[row][j] -= f * inv[col][j];
      }
    }
  }
  return inv;
}
constexpr Matrix kHermiteInverse = hermite_inverse();

// The Hermite basis, bounded: kBasisBounds[e][k][j] ≥ sup over [0, 1] of the j-th derivative of
// the degree-9 polynomial whose k-th derivative is 1 at end e (0: x = 0, 1: x = 1) and whose other
// nine end derivatives vanish. A piece whose end data are off by δ in x-units is off by
// Σ δ·(these)/h^j in the j-th time derivative (docs/method.md §16).
using BasisBounds = std::array<std::array<std::array<double, kBoundedOrders>, kEnds>, 2>;

constexpr double factorial(int k) {
  return k <= 1 ? 1.0 : double(k) * factorial(k - 1);
}
constexpr double binomial(int n, int k) {
  return factorial(n) / (factorial(k) * factorial(n - k));
}
constexpr double magnitude_of(double x) {
  return x < 0.0 ? -x : x;
}

// Largest Bernstein coefficient magnitude of Σ dᵢxⁱ (degree n): a bound on it over [0, 1].
constexpr double power_form_bound(const std::array<double, kD + 1>& d, int n) {
  double bound = 0.0;
  for (int i = 0; i <= n; ++i) {
    double b = 0.0;
    for (int m = 0; m <= i; ++m) b += binomial(i, m) / binomial(n, m) * d[size_t(m)];
    bound = std::max(bound, magnitude_of(b));
  }
  return bound;
}

constexpr BasisBounds hermite_basis_bounds() {
  BasisBounds out{};
  for (size_t end = 0; end < 2; ++end) {
    for (int k = 0; k < kEnds; ++k) {
      std::array<double, kD + 1> c{};
      Residuals r{};
      if (end == 0) {
        c[size_t(k)] = 1.0 / factorial(k);
        for (int i = 0; i <= k; ++i) r[size_t(i)] = -1.0 / factorial(k - i);
      } else {
        r[size_t(k)] = 1.0;
      }
      for (size_t i = 0; i < size_t(kEnds); ++i) {
        for (size_t m = 0; m < size_t(kEnds); ++m) c[size_t(kEnds) + i] += kHermiteInverse[i][m] * r[m];
      }
      for (int j = 0; j < kBoundedOrders; ++j) {
        std::array<double, kD + 1> d{};
        for (int i = 0; i + j <= kD; ++i) d[size_t(i)] = c[size_t(i + j)] * factorial(i + j) / factorial(i);
        out[end][size_t(k)][size_t(j)] = power_form_bound(d, kD - j);
      }
    }
  }
  return out;
}
constexpr BasisBounds kBasisBounds = hermite_basis_bounds();

// kFalling[k][i] = i!/(i − k)!, the factor of cᵢ in the k-th derivative of Σ cᵢxⁱ at x = 1 (0 for i < k).
constexpr std::array<std::array<double, kD + 1>, kEnds> falling_factorials() {
  std::array<std::array<double, kD + 1>, kEnds> out{};
  for (int k = 0; k < kEnds; ++k) {
    for (int i = k; i <= kD; ++i) out[size_t(k)][size_t(i)] = factorial(i) / factorial(i - k);
  }
  return out;
}
constexpr auto kFalling = falling_factorials();

// The interpolation error of the exact data (docs/method.md §16). In local time x ∈ [0, 1] the error
// of the degree-9 Hermite interpolant is e(x) = ∫ K(x, s)·f⁽¹⁰⁾(s) ds for its Peano kernel K. With
// f⁽¹⁰⁾(s) = F₀ + F₁·(s − x₀) + R(s), the first two terms give exactly w(x)·(α + β·x), where
// w = x⁵(x − 1)⁵/10! (the error of x¹⁰/10!; x¹¹'s is x⁵(x − 1)⁵(x + 5)), α = F₀ + F₁·(5/11 − x₀) and
// β = F₁/11. The rest is at most sup|f⁽¹²⁾|/2 · ∫|K_j|·(s − x₀)² ≤ sup|f⁽¹²⁾|·(kSpread[j] + (x₀ −
// ½)²·kPeano[j]). kPeano[j] = sup over x of ∫|K_j(x, s)| ds and kSpread[j] = sup over x of ∫|K_j(x, s)|·(s −
// ½)² ds, both by quadrature and rounded up by 2 % (K_j: the kernel of the j-th derivative).
constexpr std::array<double, kBoundedOrders> kPeano{2.75e-10, 1.143e-9, 1.098e-8, 9.59e-8};
constexpr std::array<double, kBoundedOrders> kSpread{5.2e-12, 2.14e-11, 2.0e-10, 1.72e-9};
// The error shapes on a grid: kShape[0][j][k] is w⁽ʲ⁾ and kShape[1][j][k] is (x·w)⁽ʲ⁾ at x = k/kGrid.
// Between grid points |g| exceeds the larger end value by at most (1/kGrid)²/8 · sup|g″| (linear
// interpolation's error), and kShapeCurvature[s][j] ≥ sup|w⁽ʲ⁺²⁾| (s = 0), sup|(x·w)⁽ʲ⁺²⁾| (s = 1),
// from Bernstein coefficients in degree kElevated.
constexpr int kShapeDegree = 11;
constexpr int kGrid = 16;
constexpr int kElevated = 40;
using ShapeGrid = std::array<std::array<std::array<double, kGrid + 1>, kBoundedOrders>, 2>;
using ShapeCurvature = std::array<std::array<double, kBoundedOrders>, 2>;
using PowerCoefficients = std::array<double, kShapeDegree + 1>;

// w = x⁵(x − 1)⁵/10! = Σ C(5, i)·(−1)^(5−i)·x^(5+i)/10!, and x·w.
constexpr std::array<PowerCoefficients, 2> shape_polynomials() {
  std::array<PowerCoefficients, 2> power{};
  for (int i = 0; i <= 5; ++i) {
    const double c = binomial(5, i) * ((5 - i) % 2 == 0 ? 1.0 : -1.0) / factorial(10);
    power[0][size_t(5 + i)] = c;
    power[1][size_t(6 + i)] = c;
  }
  return power;
}

constexpr PowerCoefficients derivative_of(const PowerCoefficients& c, int order) {
  PowerCoefficients d{};
  for (int i = 0; i + order <= kShapeDegree; ++i)
    d[size_t(i)] = c[size_t(i + order)] * factorial(i + order) / factorial(i);
  return d;
}

constexpr ShapeGrid shape_grid() {
  ShapeGrid out{};
  const auto power = shape_polynomials();
  for (size_t s = 0; s < 2; ++s) {
    for (int j = 0; j < kBoundedOrders; ++j) {
      const PowerCoefficients d = derivative_of(power[s], j);
      for (int k = 0; k <= kGrid; ++k) {
        const double x = double(k) / kGrid;
        double y = 0.0;
        for (int i = kShapeDegree; i >= 0; --i) y = y * x + d[size_t(i)];
        out[s][size_t(j)][size_t(k)] = y;
      }
    }
  }
  return out;
}

constexpr ShapeCurvature shape_curvature() {
  ShapeCurvature out{};
  const auto power = shape_polynomials();
  for (size_t s = 0; s < 2; ++s) {
    for (int j = 0; j < kBoundedOrders; ++j) {
      const PowerCoefficients d = derivative_of(power[s], j + 2);
      double bound = 0.0;
      for (int i = 0; i <= kElevated; ++i) {
        double b = 0.0;
        for (int m = 0; m <= std::min(i, kShapeDegree); ++m)
          b += binomial(i, m) / binomial(kElevated, m) * d[size_t(m)];
        bound = std::max(bound, magnitude_of(b));
      }
      out[s][size_t(j)] = bound;
    }
  }
  return out;
}

constexpr ShapeGrid kShape = shape_grid();
constexpr ShapeCurvature kShapeCurvature = shape_curvature();

// p⁽ᵏ⁾ = dᵏ⁻¹v/dtᵏ⁻¹ = N_{k−1}/t′^(2k−3): the recursion runs to N₁₁, for p⁽¹²⁾.
constexpr int kLastNumerator = 11;

template <size_t N>
double sum_abs(const std::array<double, N>& c) {
  double s = 0.0;
  for (const double x : c) s += std::abs(x);
  return s;
}

double rounding(double operations) {
  return kRoundingPerOperation * kEpsilon * operations;
}

struct Peaks {
  double acceleration = 0.0;
  double jerk = 0.0;
};

// The largest |a| and |j| at kPeakSamples parameter values: at most the true peaks, so that a share
// of them is at most that share of the peak.
Peaks sampled_peaks(const BezierRamp& ramp) {
  Peaks peaks;
  for (int i = 0; i <= kPeakSamples; ++i) {
    const State s = ramp.state_at_parameter(double(i) / kPeakSamples);
    peaks.acceleration = std::max(peaks.acceleration, std::abs(s.acceleration));
    peaks.jerk = std::max(peaks.jerk, std::abs(s.jerk));
  }
  return peaks;
}

// A piece as the builder fits and certifies it: each polynomial on its own, in x ∈ [0, 1].
struct PieceFit {
  double start = 0.0;
  double h = 0.0;
  double p0 = 0.0;
  std::array<double, kD> dp{};                // Δposition = x·(dp₀ + dp₁x + …)
  std::array<double, kD> velocity{};          // degree 8
  std::array<double, kD - 1> acceleration{};  // degree 7
  std::array<double, kD - 2> jerk{};          // degree 6
};

/// Acceleration, jerk and snap at one end of a piece, with bounds on the rounding of the latter two.
struct EndDerivatives {
  double acceleration = 0.0, jerk = 0.0, snap = 0.0;
  double jerk_rounding = 0.0, snap_rounding = 0.0;
};

// Weights of ∫₀¹ G·t_w dw over Bernstein coefficients: ∫ B_i^(n+1)·B_j^n =
// C(n+1,i)·C(n,j)/((2n+2)·C(2n+1,i+j)).
using AreaWeights = std::array<std::array<double, BezierRamp::kMaxDegree>, BezierRamp::kMaxDegree + 1>;

AreaWeights area_weights(int n) {
  AreaWeights w{};
  auto binomial_of = [](int m, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * double(m - k + i) / double(i);
    return r;
  };
  for (int i = 0; i <= n + 1; ++i) {
    for (int j = 0; j <= n; ++j)
      w[size_t(i)][size_t(j)] =
          binomial_of(n + 1, i) * binomial_of(n, j) / (double(2 * n + 2) * binomial_of(2 * n + 1, i + j));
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
  void restricted(double lo, double hi, std::span<double> tw, std::span<double> vw) const {
    const auto n = size_t(degree_);
    std::array<Lanes, kCapacity> work;
    std::copy_n(b_.begin(), n + 1, work.begin());
    const Lanes left{lo, lo};
    for (size_t level = 1; level <= n; ++level) {
      for (size_t i = 0; i + level <= n; ++i) work[i] += left * (work[i + 1] - work[i]);
    }
    const double split = lo < 1.0 ? (hi - lo) / (1.0 - lo) : 1.0;
    const Lanes right{split, split};
    const double du = hi - lo;
    auto put = [&](size_t k) {
      tw[k] = du * work[0][0];
      vw[k] = du * work[0][1];
    };
    put(0);
    for (size_t level = 1; level <= n; ++level) {
      for (size_t i = 0; i + level <= n; ++i) work[i] += right * (work[i + 1] - work[i]);
      put(level);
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
  double tw0 = 0.0;                // t_w(0)
  double beyond_slope = 0.0;       // G(1), G = v − v₀ − a₀·E with E = t − t₀
  double beyond_area = 0.0;        // H(1) = ∫ G dt, so that Δp = v₀h + a₀h²/2 + H(1)
  double start_residual = 0.0;     // v_w(0) − a₀·t_w(0): the rounding of a₀
  double rise_acceleration = 0.0;  // a(1) − a(0)
  EndDerivatives start, end;
  // Bounds on the rounding of G(1), H(1) and the rise, from the sizes of the terms they are made of.
  double slope_rounding = 0.0, area_rounding = 0.0, rise_rounding = 0.0;

  PieceFrame(std::span<const double> tw, std::span<const double> vw, const AreaWeights& weights) {
    const size_t n = tw.size() - 1;
    start = end_derivatives(tw, vw, false);
    end = end_derivatives(tw, vw, true);
    const double a0 = start.acceleration;
    tw0 = tw[0];
    const double vw0 = vw[0];
    // G′ = (v_w − v_w(0)) − a₀·(t_w − t_w(0)) + (v_w(0) − a₀·t_w(0)), the last a rounding residual
    // taken exactly; G its antiderivative, coefficient by coefficient.
    start_residual = std::fma(-a0, tw0, vw0);
    std::array<double, BezierRamp::kMaxDegree + 1> g{};
    double g_slope_size = 0.0, g_size = 0.0, sum_tw = 0.0, tw_size = 0.0;
    for (size_t i = 0; i <= n; ++i) {
      const double dv = vw[i] - vw0, dt = tw[i] - tw0;
      const double slope = (dv - a0 * dt) + start_residual;
      g[i + 1] = g[i] + slope / double(n + 1);
      g_slope_size = std::max(g_slope_size, std::abs(dv) + std::abs(a0 * dt));
      g_size = std::max(g_size, std::abs(g[i + 1]));
      sum_tw += tw[i];
      tw_size = std::max(tw_size, std::abs(tw[i]));
    }
    h = sum_tw / double(n + 1);
    beyond_slope = g[n + 1];
    for (size_t i = 1; i <= n + 1; ++i) {
      for (size_t j = 0; j <= n; ++j) beyond_area += g[i] * tw[j] * weights[i][j];
    }
    // Δa = v_w(1)/t_w(1) − v_w(0)/t_w(0) = (Δv_w·t_w(0) − v_w(0)·Δt_w)/(t_w(0)·t_w(1)).
    const double tw1 = tw[n], rise_vw = vw[n] - vw0, rise_tw = tw1 - tw0;
    rise_acceleration = (rise_vw * tw0 - vw0 * rise_tw) / (tw0 * tw1);

    const double chain = rounding(double(3 * n + kD));
    slope_rounding = chain * (g_slope_size + std::abs(start_residual));
    area_rounding = tw_size * (slope_rounding + chain * g_size);
    rise_rounding = chain * (std::abs(rise_vw * tw0) + std::abs(vw0 * rise_tw)) / (tw0 * tw1);
  }

  // a = v_w/t_w, j = num/t_w³ with num = v_ww·t_w − v_w·t_ww, and snap = num_w/t_w⁴ − 3·num·t_ww/t_w⁵
  // with num_w = v_www·t_w − v_w·t_www, at w = 0 or 1, from the first or last three coefficients.
  [[nodiscard]] static EndDerivatives end_derivatives(std::span<const double> tw, std::span<const double> vw,
                                                      bool at_end) {
    const size_t n = tw.size() - 1;
    auto derivatives = [&](std::span<const double> b) {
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
    const double cube = t1 * t1 * t1;
    constexpr double kOperations = 8.0;  // the longest chain: snap's
    const double num_size = std::abs(v2 * t1) + std::abs(v1 * t2);
    return {v1 / t1, num / cube, (num_w - 3.0 * num * t2 / t1) / (cube * t1),
            rounding(kOperations) * num_size / cube,
            rounding(kOperations) *
                (std::abs(v3 * t1) + std::abs(v1 * t3) + 3.0 * num_size * std::abs(t2 / t1)) / (cube * t1)};
  }
};

/// A polynomial Σ sᵢ·wⁱ(1 − w)ⁿ⁻ⁱ on [0, 1]: the Bernstein form with its binomials folded into the
/// coefficients (sᵢ = bᵢ·C(n, i)), where a product is a convolution and the derivative is
/// Σ ((i + 1)·sᵢ₊₁ − (n − i)·sᵢ)·wⁱ(1 − w)ⁿ⁻¹⁻ⁱ: the once-per-ramp recursion to N₁₁, in `Real`.
template <class Real>
class ScaledPolynomial {
 public:
  explicit ScaledPolynomial(const BernsteinPolynomial& p) : degree_(p.degree()) {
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
  friend ScaledPolynomial operator*(const ScaledPolynomial& a, const ScaledPolynomial& b) {
    ScaledPolynomial p(a.degree_ + b.degree_);
    for (size_t i = 0; i <= size_t(a.degree_); ++i) {
      for (size_t j = 0; j <= size_t(b.degree_); ++j) p.s_[i + j] += a.s_[i] * b.s_[j];
    }
    return p;
  }
  /// a − f·b, of the same degree.
  [[nodiscard]] ScaledPolynomial minus(double f, const ScaledPolynomial& b) const {
    ScaledPolynomial out = *this;
    for (size_t i = 0; i <= size_t(degree_); ++i) out.s_[i] -= Real(f) * b.s_[i];
    return out;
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
  explicit ScaledPolynomial(int degree) : degree_(degree) { std::fill_n(s_.begin(), degree + 1, Real(0)); }
  std::array<Real, BernsteinPolynomial::kMaxDegree + 1> s_;
  int degree_ = 0;
};

// The recursion's rounding, amplified by every derivative, decides high-degree ramps' short pieces:
// from this ramp degree on it runs in long double.
constexpr int kExtendedPrecisionDegree = 9;

/// N₉ and N₁₁ of a ramp, with bounds on their coefficients' rounding.
struct HighNumerators {
  BernsteinPolynomial tenth, twelfth;
  double tenth_error = 0.0, twelfth_error = 0.0;
};

template <class Real>
HighNumerators high_numerators(const BernsteinPolynomial& time_slope,
                               const BernsteinPolynomial& velocity_slope) {
  const BernsteinPolynomial curvature = time_slope.derivative();
  const double t1 = time_slope.max_abs_coefficient(), t2 = curvature.max_abs_coefficient();
  const double unit = double(std::numeric_limits<Real>::epsilon());
  const ScaledPolynomial<Real> t_slope(time_slope), t_curvature(curvature);
  ScaledPolynomial<Real> n(velocity_slope);
  HighNumerators out;
  double error = 0.0;  // ≥ |computed − exact| for every (unscaled) coefficient of N_k
  for (int k = 1; k < kLastNumerator; ++k) {
    if (k == kLastNumerator - 2) {
      out.tenth = n.unscaled();
      out.tenth_error = error + 4.0 * kEpsilon * out.tenth.max_abs_coefficient();  // and its conversion
    }
    const ScaledPolynomial<Real> slope = n.derivative();
    const double weight = 2.0 * k - 1.0;
    const ScaledPolynomial<Real> next = (slope * t_slope).minus(weight, n * t_curvature);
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
/// p⁽¹⁰⁾ = N₉/t′¹⁷, p⁽¹¹⁾ = N₁₀/t′¹⁹ and p⁽¹²⁾ = N₁₁/t′²¹. N₉ … N₁₁ are built once per ramp; at a piece's
/// middle N₉, N₉′, N₉″ and t′, t″, t‴ come from fast evaluations, N₁₀ and N₁₁ from them. Over the
/// piece, |N₁₁| is bounded by its value at the middle and its largest slope over the ramp, and t′ from
/// below by its Taylor expansion.
class InterpolationBound {
  // N₉ and t′ are needed with their first derivatives only. N₁₁ is bounded by its Taylor expansion
  // about a piece's middle, whose last term is bounded over the whole ramp: N₁₁ grows fast with each
  // derivative, so the expansion takes seven of them before that term.
  static constexpr int kValueAndSlope = 2;
  static constexpr int kTwelfthOrders = BernsteinJet::kMaxOrders;

 public:
  InterpolationBound() = default;
  InterpolationBound(const BernsteinPolynomial& time_slope, const BernsteinPolynomial& velocity_slope,
                     double min_time_slope)
      : slope_(time_slope, kValueAndSlope), min_slope_(min_time_slope) {
    const BernsteinPolynomial curvature = time_slope.derivative();
    const double t1 = time_slope.max_abs_coefficient(), t2 = curvature.max_abs_coefficient();
    const HighNumerators high = time_slope.degree() + 1 >= kExtendedPrecisionDegree
                                    ? high_numerators<long double>(time_slope, velocity_slope)
                                    : high_numerators<double>(time_slope, velocity_slope);
    tenth_ = BernsteinJet(high.tenth, kValueAndSlope);
    tenth_error_ = jet_errors(high.tenth, high.tenth_error, kValueAndSlope).first;
    twelfth_ = BernsteinJet(high.twelfth, kTwelfthOrders);
    const auto [errors, top] = jet_errors(high.twelfth, high.twelfth_error, kTwelfthOrders);
    twelfth_error_ = errors;
    twelfth_top_ = top / factorial(kTwelfthOrders);
    const double slope_evaluation = rounding(double(time_slope.degree() + 4));
    slope_quadratic_ = (1.0 + slope_evaluation) * curvature.derivative().max_abs_coefficient() / 2.0;
    slope_rounding_ = slope_evaluation * (t1 + t2);
  }

  /// ≤ min t′ within r of the parameter where t′ and its derivatives are `t`, and at least the ramp's min t′.
  [[nodiscard]] double slope_floor(double r, const BernsteinJet::Values& t) const {
    return std::max(min_slope_, t[0] - r * (std::abs(t[1]) + r * slope_quadratic_) - slope_rounding_);
  }

  /// Bounds on the interpolation error of the piece over parameters [lo, hi], of duration h, whose
  /// middle parameter lies at local time x0 ∈ [0, 1].
  struct PieceBound {
    RampErrorBound bound;
    /// The exact-data terms alone (w·(α + β·x)), which shrink like h^(10−j) as the piece does: what
    /// decides how many halvings a failing piece needs.
    std::array<double, kBoundedOrders> leading{};
  };
  [[nodiscard]] PieceBound on_piece(double lo, double hi, double h, double x0) const {
    const double r = 0.5 * (hi - lo), m = 0.5 * (lo + hi);
    const BernsteinJet::Values n = tenth_.at(m), t = slope_.at(m);
    const double floor = slope_floor(r, t);
    // N₁₀ and N₁₁ at the middle, and what the rounding of N₉'s coefficients and values leaves in them.
    const double t_1 = t[0], t_2 = t[1];
    const double n10 = n[1] * t_1 - 17.0 * n[0] * t_2;
    const double e0 = tenth_error_[0], e1 = tenth_error_[1];
    const double e10 = e1 * std::abs(t_1) + 17.0 * e0 * std::abs(t_2) +
                       rounding(4.0) * (std::abs(n[1] * t_1) + 17.0 * std::abs(n[0] * t_2));
    // |N₁₁| over the piece: its Taylor expansion about the middle, the cubic term over the ramp.
    const BernsteinJet::Values n11 = twelfth_.at(m);
    double n11_bound = twelfth_top_;
    for (size_t k = size_t(kTwelfthOrders); k-- > 0;)
      n11_bound = (std::abs(n11[k]) + twelfth_error_[k]) / factorial(int(k)) + r * n11_bound;
    // In local-time units: F₀ = h¹⁰·p⁽¹⁰⁾, F₁ = h¹¹·p⁽¹¹⁾ at the middle, F₂ ≥ h¹²·|p⁽¹²⁾| over the piece.
    const double h2 = h * h, h4 = h2 * h2, h10 = h4 * h4 * h2;
    const double t17 = integer_power(t_1, 17), t19 = t17 * t_1 * t_1;
    const double f0 = h10 * n[0] / t17, f1 = h10 * h * n10 / t19;
    constexpr double kPowerRounding = 48.0;  // the powers' and quotients' roundings, generously
    const double f0_error = h10 * (e0 + rounding(kPowerRounding) * std::abs(n[0])) / t17;
    const double f1_error = h10 * h * (e10 + rounding(kPowerRounding) * std::abs(n10)) / t19;
    const double f2 = (1.0 + rounding(kPowerRounding)) * h10 * h2 * n11_bound / integer_power(floor, 21);
    const double alpha = f0 + f1 * (5.0 / 11.0 - x0), beta = f1 / 11.0;
    const double alpha_error = f0_error + f1_error * std::abs(5.0 / 11.0 - x0), beta_error = f1_error / 11.0;
    const double off_middle = (x0 - 0.5) * (x0 - 0.5);
    PieceBound out;
    std::array<double, kBoundedOrders> e{};
    double per_h = 1.0;
    for (size_t j = 0; j < size_t(kBoundedOrders); ++j) {
      double shape = 0.0;
      for (size_t k = 0; k <= size_t(kGrid); ++k)
        shape = std::max(shape, std::abs(alpha * kShape[0][j][k] + beta * kShape[1][j][k]));
      constexpr double kBetweenGridPoints = 1.0 / (8.0 * kGrid * kGrid);
      shape += kBetweenGridPoints *
               (std::abs(alpha) * kShapeCurvature[0][j] + std::abs(beta) * kShapeCurvature[1][j]);
      // The shapes' sups: kPeano[j] for w⁽ʲ⁾, and at most kPeano[j] + j·kPeano[j − 1] for (x·w)⁽ʲ⁾.
      const double b_size = kPeano[j] + (j > 0 ? double(j) * kPeano[j - 1] : 0.0);
      const double rest = f2 * (kSpread[j] + off_middle * kPeano[j]);
      out.leading[j] = shape * per_h;
      e[j] =
          ((1.0 + rounding(double(kGrid))) * shape + alpha_error * kPeano[j] + beta_error * b_size + rest) *
          per_h;
      per_h /= h;
    }
    out.bound = {e[0], e[1], e[2], e[3]};
    return out;
  }

 private:
  // For a polynomial whose coefficients are within `error` of the exact ones: bounds on the rounding
  // of a jet's first `orders` values wherever they are evaluated, and a bound on the exact
  // polynomial's next derivative over the whole ramp. A derivative's coefficient error is at most
  // 2n times its polynomial's.
  static std::pair<BernsteinJet::Values, double> jet_errors(const BernsteinPolynomial& n, double error,
                                                            int orders) {
    const double evaluation = rounding(double(n.degree() + 4));
    const double spread = 2.0 * n.degree();
    BernsteinJet::Values errors{};
    BernsteinPolynomial derivative = n;
    for (size_t k = 0; k < size_t(orders); ++k, error *= spread) {
      errors[k] = error + evaluation * derivative.max_abs_coefficient();
      derivative = derivative.derivative();
    }
    return {errors, derivative.max_abs_coefficient() + error};
  }

  BernsteinJet tenth_, twelfth_, slope_;
  BernsteinJet::Values tenth_error_{}, twelfth_error_{};
  double twelfth_top_ = 0.0;  // ≥ max |N₁₁⁽ᵏ⁾|/k! over the ramp, k = kTwelfthOrders
  double min_slope_ = 0.0;
  double slope_quadratic_ = 0.0;  // max |t‴|/2 over the ramp
  double slope_rounding_ = 0.0;
};

}  // namespace

/// Builds a compiled ramp by halving the ramp time until every piece is certified.
class CompiledRamp::Builder {
 public:
  explicit Builder(const BezierRamp& ramp);
  [[nodiscard]] std::optional<CompiledRamp> build();

 private:
  /// A piece end: curve parameter, the dyadic time it was solved for, the time of the parameter itself
  /// (the two differ by the solver's rounding, and a piece must be where its data are), position and
  /// velocity.
  struct End {
    double u = 0.0;
    double tau = 0.0;
    double time = 0.0;
    double position = 0.0;
    double velocity = 0.0;
  };
  [[nodiscard]] End end_at(double u, double tau) const;
  [[nodiscard]] PieceFit fitted(const End& a, const PieceFrame& f) const;
  [[nodiscard]] static Piece packed(const PieceFit& fit);
  [[nodiscard]] std::optional<RampErrorBound> certified(const PieceFit& piece, const PieceFrame& f,
                                                        const RampErrorBound& interpolation) const;
  /// How many halvings (1 … kMaxSkippedLevels) bring a failing piece's bound within the tolerances,
  /// its terms shrinking with h at their orders: the piece skips the levels in between, each one
  /// attempt saved.
  [[nodiscard]] int halvings_needed(const InterpolationBound::PieceBound& piece) const;
  /// The largest share of its tolerance that a bound takes: above 1 the piece fails.
  [[nodiscard]] double excess(const RampErrorBound& e) const;
  /// Adds the pieces of [a, b] at `depth`; false when the ramp needs too many.
  bool add(const End& a, const End& b, int depth);
  /// The compiled ramp, from the pieces (which it takes).
  [[nodiscard]] CompiledRamp assembled();

  const BezierRamp& ramp_;
  BernsteinPolynomial time_slope_, velocity_slope_;  // dt/du, dv/du
  BernsteinPolynomial time_, velocity_, position_;   // t, v, ∫ v·dt/du du
  SlopePair slopes_;                                 // dt/du and dv/du side by side
  InterpolationBound interpolation_;
  AreaWeights area_weights_;
  RampErrorBound tolerance_;
  std::vector<Piece> pieces_;
  std::vector<double> starts_, lengths_;
  std::vector<int> depths_;
  RampErrorBound bound_;
};

CompiledRamp::Builder::Builder(const BezierRamp& ramp) : ramp_(ramp) {
  const BezierRamp::ControlPolygon polygon = ramp.control_points();
  time_ = BernsteinPolynomial(polygon.times);
  velocity_ = BernsteinPolynomial(polygon.velocities);
  time_slope_ = time_.derivative();
  velocity_slope_ = velocity_.derivative();
  position_ = (velocity_ * time_slope_).antiderivative();
  slopes_ = SlopePair(time_slope_, velocity_slope_);
  interpolation_ = InterpolationBound(time_slope_, velocity_slope_, ramp.min_time_derivative());
  area_weights_ = area_weights(time_slope_.degree());
  pieces_.reserve(kExpectedPieces);
  starts_.reserve(kExpectedPieces + 1);
  lengths_.reserve(kExpectedPieces);
  depths_.reserve(kExpectedPieces);
  const Peaks peaks = sampled_peaks(ramp);
  tolerance_ = {kCompiledPositionShare * ramp.distance(), kCompiledVelocityShare * ramp.velocity(),
                kCompiledAccelerationShare * peaks.acceleration, kCompiledJerkShare * peaks.jerk};
}

std::optional<CompiledRamp> CompiledRamp::Builder::build() {
  if (!add(end_at(0.0, 0.0), end_at(1.0, ramp_.time()), 0)) return std::nullopt;
  return assembled();
}

CompiledRamp::Builder::End CompiledRamp::Builder::end_at(double u, double tau) const {
  return {u, tau, time_.value_by_horner(u), position_.value_by_horner(u), velocity_.value_by_horner(u)};
}

// A piece is fitted only once the interpolation error of the exact data, which needs no fit, is
// within the tolerances; the fit's own rounding is added after.
bool CompiledRamp::Builder::add(const End& a, const End& b, int depth) {
  const double h = b.time - a.time;
  const double x0 = (time_.value_by_horner(0.5 * (a.u + b.u)) - a.time) / h;
  const InterpolationBound::PieceBound piece_bound = interpolation_.on_piece(a.u, b.u, h, x0);
  const RampErrorBound& interpolation = piece_bound.bound;
  const double over = excess(interpolation);
  if (over <= 1.0) {
    std::array<double, SlopePair::kCapacity> tw, vw;
    const auto n = size_t(slopes_.degree()) + 1;
    slopes_.restricted(a.u, b.u, {tw.data(), n}, {vw.data(), n});
    const PieceFrame frame({tw.data(), n}, {vw.data(), n}, area_weights_);
    const PieceFit piece = fitted(a, frame);
    if (const auto bound = certified(piece, frame, interpolation)) {
      if (int(pieces_.size()) == kMaxPieces) return false;
      pieces_.push_back(packed(piece));
      starts_.push_back(piece.start);
      lengths_.push_back(piece.h);
      depths_.push_back(depth);
      bound_ = {std::max(bound_.position, bound->position), std::max(bound_.velocity, bound->velocity),
                std::max(bound_.acceleration, bound->acceleration), std::max(bound_.jerk, bound->jerk)};
      return true;
    }
  }
  if (depth == kMaxDepth) return false;
  // The bound shrinks at least like h⁷ (the jerk's order): a large excess skips the levels in
  // between, each skipped level one attempt saved.
  const int levels =
      std::clamp(halvings_needed(piece_bound), 1, std::min(kMaxSkippedLevels, kMaxDepth - depth));
  const int parts = 1 << levels;
  End start = a;
  for (int i = 1; i <= parts; ++i) {
    const double tau = a.tau + (b.tau - a.tau) * double(i) / double(parts);
    const End end = i == parts ? b : end_at(ramp_.parameter_at(tau), tau);
    if (!add(start, end, depth + levels)) return false;
    start = end;
  }
  return true;
}

// The degree-9 Hermite interpolant of the position over the piece. Its end residuals are each formed
// from a quantity as small as the residual itself (docs/method.md §16).
PieceFit CompiledRamp::Builder::fitted(const End& a, const PieceFrame& f) const {
  const double h = f.h;
  const double v0 = a.velocity, a0 = f.start.acceleration, j0 = f.start.jerk, s0 = f.start.snap;
  const double j1 = f.end.jerk, s1 = f.end.snap;
  std::array<double, kD + 1> c{};
  c[1] = v0 * h;
  c[2] = a0 * h * h / 2.0;
  c[3] = j0 * h * h * h / 6.0;
  c[4] = s0 * h * h * h * h / 24.0;
  const Residuals r{f.beyond_area - (c[3] + c[4]), h * (f.beyond_slope - h * h * (j0 / 2.0 + h * s0 / 6.0)),
                    h * h * (f.rise_acceleration - h * (j0 + h * s0 / 2.0)), h * h * h * (j1 - j0 - h * s0),
                    h * h * h * h * (s1 - s0)};
  for (size_t i = 0; i < size_t(kEnds); ++i) {
    for (size_t k = 0; k < size_t(kEnds); ++k) c[size_t(kEnds) + i] += kHermiteInverse[i][k] * r[k];
  }
  PieceFit p;
  p.start = a.time;
  const double per_h = 1.0 / h, per_h2 = per_h * per_h, per_h3 = per_h2 * per_h;
  p.h = h;
  p.p0 = a.position;
  for (size_t k = 0; k < size_t(kD); ++k) {
    p.dp[k] = c[k + 1];
    p.velocity[k] = double(k + 1) * c[k + 1] * per_h;
    if (k + 2 <= size_t(kD)) p.acceleration[k] = double((k + 2) * (k + 1)) * c[k + 2] * per_h2;
    if (k + 3 <= size_t(kD)) p.jerk[k] = double((k + 3) * (k + 2) * (k + 1)) * c[k + 3] * per_h3;
  }
  p.velocity[0] = v0;
  p.acceleration[0] = a0;
  p.jerk[0] = j0;
  return p;
}

int CompiledRamp::Builder::halvings_needed(const InterpolationBound::PieceBound& piece) const {
  const std::array<double, kBoundedOrders> tolerance{tolerance_.position, tolerance_.velocity,
                                                     tolerance_.acceleration, tolerance_.jerk};
  // The halvings after which the leading terms, shrinking like h^(10−j), are still above the
  // tolerances: the rest of the bound shrinks faster, but predicted from a long piece it overshoots.
  double halvings = 1.0;
  for (size_t j = 0; j < size_t(kBoundedOrders); ++j) {
    const double share = piece.leading[j] / tolerance[j];
    if (!(share < kMaxSkipExcess)) return kMaxSkippedLevels;  // NaN too
    if (share > 1.0) halvings = std::max(halvings, std::log2(share) / double(kInterpolationOrder - int(j)));
  }
  return std::min(int(halvings), kMaxSkippedLevels);
}

double CompiledRamp::Builder::excess(const RampErrorBound& e) const {
  const double over = std::max({e.position / tolerance_.position, e.velocity / tolerance_.velocity,
                                e.acceleration / tolerance_.acceleration, e.jerk / tolerance_.jerk});
  // NaN (a piece too short for its numbers) counts as failing.
  return over == over ? over : std::numeric_limits<double>::infinity();
}

// The piece's error is that of the exact data's interpolant (the Peano bounds) plus that of the
// polynomial with the fit's end-data gaps: the fit is p₀ + c₁x + c₂x² + R(x), and R is compared with
// H(x) = f − p₀ − v₀hx − a₀h²x²/2, whose end data the frame holds (docs/method.md §16).
std::optional<RampErrorBound> CompiledRamp::Builder::certified(const PieceFit& piece, const PieceFrame& f,
                                                               const RampErrorBound& interpolation) const {
  const double h = f.h;
  const std::array<double, kEnds> scale{1.0, h, h * h, h * h * h, h * h * h * h};
  // R's end data in x-units: derivatives 0 … 4 at x = 1, from c₃ … c₉, with their rounding.
  std::array<double, kEnds> far{}, far_size{};
  for (int k = 0; k < kEnds; ++k) {
    for (int i = 3; i <= kD; ++i) {
      const double term = piece.dp[size_t(i - 1)] * kFalling[size_t(k)][size_t(i)];
      far[size_t(k)] += term;
      far_size[size_t(k)] += std::abs(term);
    }
  }
  const double c3 = piece.dp[2], c4 = piece.dp[3];
  const double sum_rounding = rounding(double(kD));
  const std::array<double, kEnds> start_gap{
      0.0, 0.0, scale[2] * std::abs(f.start_residual / f.tw0),
      sum_rounding * std::abs(6.0 * c3) + scale[3] * f.start.jerk_rounding,
      sum_rounding * std::abs(24.0 * c4) + scale[4] * f.start.snap_rounding};
  const std::array<double, kEnds> target{f.beyond_area, h * f.beyond_slope, scale[2] * f.rise_acceleration,
                                         scale[3] * f.end.jerk, scale[4] * f.end.snap};
  const std::array<double, kEnds> target_rounding{f.area_rounding, h * f.slope_rounding,
                                                  scale[2] * f.rise_rounding, scale[3] * f.end.jerk_rounding,
                                                  scale[4] * f.end.snap_rounding};
  std::array<double, kEnds> end_gap{};
  for (size_t k = 0; k < size_t(kEnds); ++k)
    end_gap[k] = std::abs(far[k] - target[k]) + sum_rounding * far_size[k] + target_rounding[k];

  std::array<double, kBoundedOrders> gaps{};
  for (size_t j = 0; j < size_t(kBoundedOrders); ++j) {
    for (size_t k = 0; k < size_t(kEnds); ++k)
      gaps[j] += start_gap[k] * kBasisBounds[0][k][j] + end_gap[k] * kBasisBounds[1][k][j];
    gaps[j] /= scale[j];
  }
  // Evaluating the piece: a chain of kD multiply–adds over its coefficients.
  const double evaluation = rounding(double(kD));
  const RampErrorBound e{
      interpolation.position + gaps[0] +
          evaluation * (std::abs(piece.p0) + sum_abs(piece.dp) + std::abs(piece.velocity[0]) * h),
      interpolation.velocity + gaps[1] + evaluation * sum_abs(piece.velocity),
      interpolation.acceleration + gaps[2] + evaluation * sum_abs(piece.acceleration),
      interpolation.jerk + gaps[3] + evaluation * sum_abs(piece.jerk)};
#ifdef TAKT_PROBE
  std::fprintf(stderr, "  cert: pos %g+%g vel %g+%g acc %g+%g jerk %g+%g\n",
               interpolation.position / tolerance_.position, gaps[0] / tolerance_.position,
               interpolation.velocity / tolerance_.velocity, gaps[1] / tolerance_.velocity,
               interpolation.acceleration / tolerance_.acceleration, gaps[2] / tolerance_.acceleration,
               interpolation.jerk / tolerance_.jerk, gaps[3] / tolerance_.jerk);
#endif
  if (!(excess(e) <= 1.0)) return std::nullopt;
  return e;
}

CompiledRamp::Piece CompiledRamp::Builder::packed(const PieceFit& fit) {
  Piece p;
  p.p0 = fit.p0;
  for (size_t k = 0; k < size_t(kD); ++k) p.position_velocity[k] = Pair{fit.dp[k], fit.velocity[k]};
  for (size_t k = 0; k + 1 < size_t(kD); ++k) {
    p.acceleration_jerk[k] = Pair{fit.acceleration[k], k < fit.jerk.size() ? fit.jerk[k] : 0.0};
  }
  return p;
}

CompiledRamp CompiledRamp::Builder::assembled() {
  CompiledRamp out;
  const int depth = *std::max_element(depths_.begin(), depths_.end());
  const int cells = 1 << depth;
  out.cells_.reserve(size_t(cells) + 1);
  for (size_t i = 0; i < pieces_.size(); ++i) {
    const Cell cell{starts_[i], 1.0 / lengths_[i], std::uint32_t(i)};
    out.cells_.insert(out.cells_.end(), size_t(1) << (depth - depths_[i]), cell);
  }
  out.cells_.push_back(out.cells_.back());
  out.starts_ = std::move(starts_);
  out.starts_.push_back(ramp_.time());
  out.pieces_ = std::move(pieces_);
  out.cells_per_second_ = double(cells) / ramp_.time();
  out.time_ = ramp_.time();
  out.distance_ = ramp_.distance();
  out.velocity_ = ramp_.velocity();
  out.bound_ = bound_;
  out.tolerance_ = tolerance_;
  return out;
}

std::optional<CompiledRamp> CompiledRamp::compile(const BezierRamp& ramp) {
  return Builder(ramp).build();
}

std::vector<double> CompiledRamp::piece_starts() const {
  return {starts_.begin(), starts_.end() - 1};
}

CompiledRamp::Cursor CompiledRamp::cursor_at(double tau) const {
  const Cell& c = cells_[size_t(tau * cells_per_second_)];
  return {c.start, starts_[c.piece + 1], c.inverse_length, c.piece};
}

}  // namespace takt
