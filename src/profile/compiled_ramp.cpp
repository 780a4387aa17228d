#include "takt/profile/compiled_ramp.hpp"

#include <cmath>
#include <cstddef>
#include <limits>

#include "takt/math/bernstein.hpp"
#include "takt/math/polynomial.hpp"

namespace takt {
namespace {

constexpr int kD = CompiledRamp::kPieceDegree;
// Derivatives 0 … 4 are matched at each end of a piece.
constexpr int kEnds = (kD + 1) / 2;
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
// Rounding allowances are this many unit roundoffs per operation in the longest chain involved:
// generous against the worst case of the standard bounds, negligible against the tolerances.
constexpr double kRoundingPerOperation = 8.0;
// A piece whose error at this many sampled points already exceeds a tolerance is halved without
// paying for its certificate.
constexpr int kScreenPoints = 3;
// The order in h at which a piece's jerk error shrinks (a degree-9 Hermite: h⁷), and how many
// halvings one screen may skip at once.
constexpr int kErrorOrder = 7;
constexpr int kMaxSkippedLevels = 3;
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

template <size_t N>
double sum_abs(const std::array<double, N>& c) {
  double s = 0.0;
  for (const double x : c) s += std::abs(x);
  return s;
}

// Σ |cₖ|·mᵏ: a bound on |P(X)| for |X| ≤ m, the size that rounding in composing P is relative to.
template <size_t N>
double magnitude(const std::array<double, N>& c, double m) {
  double s = 0.0, power = 1.0;
  for (const double x : c) {
    s += std::abs(x) * power;
    power *= m;
  }
  return s;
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

/// The ramp over one piece, as polynomials in w ∈ [0, 1] across the piece's parameter range. Every
/// quantity the fit and the certificate need is formed as an integral of a derivative restricted to
/// the piece, so it is accurate relative to its own size: a difference of two large values (two
/// positions, two velocities) never enters, and nothing is amplified as pieces get short.
struct PieceFrame {
  BernsteinPolynomial tw, vw;            // dt/dw, dv/dw
  BernsteinPolynomial tww, vww;          // their derivatives
  BernsteinPolynomial elapsed;           // E = t − t₀
  BernsteinPolynomial beyond_slope;      // G = v − v₀ − a₀·E
  BernsteinPolynomial beyond_area;       // H = ∫ G dt, so that Δp = v₀E + a₀E²/2 + H
  double h = 0.0;                        // E(1), the piece's duration
  std::array<double, 3> start{}, end{};  // acceleration, jerk, snap at w = 0 and at w = 1

  PieceFrame(const BernsteinPolynomial& time_slope, const BernsteinPolynomial& velocity_slope, double lo,
             double hi) {
    const double du = hi - lo;
    tw = du * time_slope.restricted(lo, hi);
    vw = du * velocity_slope.restricted(lo, hi);
    tww = tw.derivative();
    vww = vw.derivative();
    const BernsteinPolynomial twww = tww.derivative(), vwww = vww.derivative();
    start = end_derivatives(twww, vwww, false);
    end = end_derivatives(twww, vwww, true);
    const double a0 = start[0];
    // G′ = vw − a₀·tw = (vw₀ − a₀·tw₀) + ∫vww − a₀·∫tww, the first term a rounding residual taken exactly.
    const double residual = std::fma(-a0, tw.coefficients().front(), vw.coefficients().front());
    elapsed = tw.antiderivative();
    h = elapsed.coefficients().back();
    beyond_slope = ((vww.antiderivative() - a0 * tww.antiderivative()) + residual).antiderivative();
    beyond_area = (beyond_slope * tw).antiderivative();
  }

  // a = vw/tw, j = num/tw³ with num = vww·tw − vw·tww, and snap = num_w/tw⁴ − 3·num·tww/tw⁵ with
  // num_w = vwww·tw − vw·twww, at w = 0 or 1, where a Bernstein polynomial is its first or last
  // coefficient.
  [[nodiscard]] std::array<double, 3> end_derivatives(const BernsteinPolynomial& twww,
                                                      const BernsteinPolynomial& vwww, bool at_end) const {
    auto at = [at_end](const BernsteinPolynomial& p) {
      return at_end ? p.coefficients().back() : p.coefficients().front();
    };
    const double t1 = at(tw), t2 = at(tww), v1 = at(vw);
    const double num = at(vww) * t1 - v1 * t2;
    const double num_w = at(vwww) * t1 - v1 * at(twww);
    const double t3 = t1 * t1 * t1;
    return {v1 / t1, num / t3, (num_w - 3.0 * num * t2 / t1) / (t3 * t1)};
  }
};

}  // namespace

/// Builds a compiled ramp by halving the ramp time until every piece is certified.
class CompiledRamp::Builder {
 public:
  explicit Builder(const BezierRamp& ramp);
  [[nodiscard]] std::optional<CompiledRamp> build();

 private:
  /// A piece end: curve parameter, time and position.
  struct End {
    double u = 0.0;
    double tau = 0.0;
    double position = 0.0;
    double velocity = 0.0;
  };
  [[nodiscard]] End end_at(double u, double tau) const;
  [[nodiscard]] PieceFit fitted(const End& a, const PieceFrame& f) const;
  [[nodiscard]] static Piece packed(const PieceFit& fit);
  /// The largest share of its tolerance that the piece's acceleration or jerk error takes at a few
  /// points: above 1 the piece cannot be certified.
  [[nodiscard]] double screen_excess(const PieceFit& piece, const End& a, const End& b) const;
  [[nodiscard]] std::optional<RampErrorBound> certified(const PieceFit& piece, const End& a, const End& b,
                                                        const PieceFrame& f) const;
  [[nodiscard]] bool within(const RampErrorBound& e) const;
  /// Adds the pieces of [a, b] at `depth`; false when the ramp needs too many.
  bool add(const End& a, const End& b, int depth);
  [[nodiscard]] CompiledRamp assembled() const;

  const BezierRamp& ramp_;
  BernsteinPolynomial time_slope_, velocity_slope_;  // dt/du, dv/du
  BernsteinPolynomial time_, velocity_, position_;   // t, v, ∫ v·dt/du du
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
  const Peaks peaks = sampled_peaks(ramp);
  tolerance_ = {kCompiledPositionShare * ramp.distance(), kCompiledVelocityShare * ramp.velocity(),
                kCompiledAccelerationShare * peaks.acceleration, kCompiledJerkShare * peaks.jerk};
}

std::optional<CompiledRamp> CompiledRamp::Builder::build() {
  if (!add(end_at(0.0, 0.0), end_at(1.0, ramp_.time()), 0)) return std::nullopt;
  return assembled();
}

CompiledRamp::Builder::End CompiledRamp::Builder::end_at(double u, double tau) const {
  return {u, tau, position_(u), velocity_(u)};
}

bool CompiledRamp::Builder::add(const End& a, const End& b, int depth) {
  const PieceFrame frame(time_slope_, velocity_slope_, a.u, b.u);
  const PieceFit piece = fitted(a, frame);
  const double excess = screen_excess(piece, a, b);
  if (excess <= 1.0) {
    if (const auto bound = certified(piece, a, b, frame)) {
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
  // The error shrinks at least like h⁷ (the jerk's order): a large excess skips the levels in
  // between, each skipped level one piece frame not built.
  const int levels = std::clamp(int(std::log2(std::max(excess, 1.0)) / kErrorOrder), 1,
                                std::min(kMaxSkippedLevels, kMaxDepth - depth));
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
  const double v0 = a.velocity, a0 = f.start[0], j0 = f.start[1], s0 = f.start[2];
  const double j1 = f.end[1], s1 = f.end[2];
  std::array<double, kD + 1> c{};
  c[1] = v0 * h;
  c[2] = a0 * h * h / 2.0;
  c[3] = j0 * h * h * h / 6.0;
  c[4] = s0 * h * h * h * h / 24.0;
  // Δa = vw₁/tw₁ − vw₀/tw₀ = (Δvw·tw₀ − vw₀·Δtw)/(tw₀·tw₁), the increments integrated.
  const double tw0 = f.tw.coefficients().front(), tw1 = f.tw.coefficients().back();
  const double vw0 = f.vw.coefficients().front();
  const double rise_vw = f.vww.integral(), rise_tw = f.tww.integral();
  const double rise_a = (rise_vw * tw0 - vw0 * rise_tw) / (tw0 * tw1);
  const Residuals r{f.beyond_area.coefficients().back() - (c[3] + c[4]),
                    h * (f.beyond_slope.coefficients().back() - h * h * (j0 / 2.0 + h * s0 / 6.0)),
                    h * h * (rise_a - h * (j0 + h * s0 / 2.0)), h * h * h * (j1 - j0 - h * s0),
                    h * h * h * h * (s1 - s0)};
  for (size_t i = 0; i < size_t(kEnds); ++i) {
    for (size_t k = 0; k < size_t(kEnds); ++k) c[size_t(kEnds) + i] += kHermiteInverse[i][k] * r[k];
  }
  PieceFit p;
  // The time of the start's parameter itself, not the dyadic time it was solved for: the two differ
  // by the solver's rounding, and the piece must be where its data are.
  p.start = time_(a.u);
  p.h = h;
  p.p0 = a.position;
  for (size_t k = 0; k < size_t(kD); ++k) {
    p.dp[k] = c[k + 1];
    p.velocity[k] = double(k + 1) * c[k + 1] / h;
    if (k + 2 <= size_t(kD)) p.acceleration[k] = double((k + 2) * (k + 1)) * c[k + 2] / (h * h);
    if (k + 3 <= size_t(kD)) p.jerk[k] = double((k + 3) * (k + 2) * (k + 1)) * c[k + 3] / (h * h * h);
  }
  p.velocity[0] = v0;
  p.acceleration[0] = a0;
  p.jerk[0] = j0;
  return p;
}

bool CompiledRamp::Builder::within(const RampErrorBound& e) const {
  return e.position <= tolerance_.position && e.velocity <= tolerance_.velocity &&
         e.acceleration <= tolerance_.acceleration && e.jerk <= tolerance_.jerk;
}

// The piece's acceleration and jerk against the ramp's at a few interior points: the quantities
// that decide nearly every split (position and velocity follow from acceleration within a piece).
double CompiledRamp::Builder::screen_excess(const PieceFit& piece, const End& a, const End& b) const {
  const Piece packed_piece = packed(piece);
  double excess = 0.0;
  for (int i = 1; i <= kScreenPoints; ++i) {
    const double u = a.u + (b.u - a.u) * double(i) / double(kScreenPoints + 1);
    const State exact = ramp_.state_at_parameter(u);
    const State c = packed_piece.at((ramp_.time_at(u) - piece.start) * (1.0 / piece.h));
    excess = std::max({excess, std::abs(c.acceleration - exact.acceleration) / tolerance_.acceleration,
                       std::abs(c.jerk - exact.jerk) / tolerance_.jerk});
  }
  // NaN (a piece too short for its numbers) counts as failing.
  return excess == excess ? excess : std::numeric_limits<double>::infinity();
}

// With X = E/h the piece's local time: acceleration error = (A(X)·tw − vw)/tw and jerk error =
// (J(X)·tw³ − (vww·tw − vw·tww))/tw³, numerators bounded by their Bernstein coefficients, tw from
// below by its own. Position and velocity errors vanish (to rounding) at both ends of the piece, so
// |e_v| ≤ h/2·|e_a| and |e_p| ≤ h²/8·|e_a| plus what is left at the ends.
std::optional<RampErrorBound> CompiledRamp::Builder::certified(const PieceFit& piece, const End& a,
                                                               const End& b, const PieceFrame& f) const {
  const double h = f.h;
  const BernsteinPolynomial& tw = f.tw;
  const BernsteinPolynomial& vw = f.vw;
  const double tw_min = std::max(tw.min_coefficient(), (b.u - a.u) * ramp_.min_time_derivative());
  if (!(tw_min > 0.0)) return std::nullopt;
  const BernsteinPolynomial x = (1.0 / h) * f.elapsed;
  const double x_max = std::max(1.0, x.max_abs_coefficient());
  const double tw_max = tw.max_abs_coefficient();

  const BernsteinPolynomial accel_error = composed(piece.acceleration, x) * tw - vw;
  const double accel_rounding = kRoundingPerOperation * kEpsilon * double(accel_error.degree() + kD) *
                                (magnitude(piece.acceleration, x_max) * tw_max + vw.max_abs_coefficient());
  const double accel = (accel_error.max_abs_coefficient() + accel_rounding) / tw_min;

  const BernsteinPolynomial tw3 = tw * tw * tw;
  const BernsteinPolynomial jerk_error = composed(piece.jerk, x) * tw3 - (f.vww * tw - vw * f.tww);
  const double jerk_rounding =
      kRoundingPerOperation * kEpsilon * double(jerk_error.degree() + kD) *
      (magnitude(piece.jerk, x_max) * tw3.max_abs_coefficient() + f.vww.max_abs_coefficient() * tw_max +
       vw.max_abs_coefficient() * f.tww.max_abs_coefficient());
  const double jerk = (jerk_error.max_abs_coefficient() + jerk_rounding) / (tw_min * tw_min * tw_min);

  // What the piece leaves at its far end, and the rounding of evaluating it: a chain of kD
  // multiply–adds over its coefficients.
  const double v0 = a.velocity, a0 = f.start[0];
  double end_rise = -(v0 * h + a0 * h * h / 2.0 + f.beyond_area.coefficients().back());
  for (const double c : piece.dp) end_rise += c;
  double end_velocity = -(v0 + a0 * h + f.beyond_slope.coefficients().back());
  for (const double c : piece.velocity) end_velocity += c;
  const double evaluation = kRoundingPerOperation * kEpsilon * double(kD);
  const RampErrorBound e{std::abs(end_rise) + h * h / 8.0 * accel +
                             evaluation * (std::abs(piece.p0) + sum_abs(piece.dp) + v0 * h),
                         std::abs(end_velocity) + h / 2.0 * accel + evaluation * sum_abs(piece.velocity),
                         accel + evaluation * sum_abs(piece.acceleration),
                         jerk + evaluation * sum_abs(piece.jerk)};
  if (!within(e)) return std::nullopt;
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

CompiledRamp CompiledRamp::Builder::assembled() const {
  CompiledRamp out;
  const int depth = *std::max_element(depths_.begin(), depths_.end());
  const int cells = 1 << depth;
  out.cells_.reserve(size_t(cells) + 1);
  for (size_t i = 0; i < pieces_.size(); ++i) {
    const Cell cell{starts_[i], 1.0 / lengths_[i], std::uint32_t(i)};
    out.cells_.insert(out.cells_.end(), size_t(1) << (depth - depths_[i]), cell);
  }
  out.cells_.push_back(out.cells_.back());
  out.starts_ = starts_;
  out.starts_.push_back(ramp_.time());
  out.pieces_ = pieces_;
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
