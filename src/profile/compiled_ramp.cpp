#include "takt/profile/compiled_ramp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "hermite_piece.hpp"
#include "interpolation_bound.hpp"
#include "piece_frame.hpp"
#include "takt/math/bernstein.hpp"
#include "takt/profile/ramp_kernel.hpp"

namespace takt {

using namespace detail;

namespace {

// The interpolant's order: its j-th derivative's error shrinks like h^(10−j). One failing attempt
// skips at most kMaxSkippedLevels halvings.
constexpr int kInterpolationOrder = kD + 1;
constexpr int kMaxSkippedLevels = 4;
// A piece skips to L levels down once the leading terms predict it needs at least L − 1 levels and
// this fraction of the next (by L − 2): they leave out the rest of the bound, so a piece predicted
// to need just over a level more fails at it; the deepest skip, predicted from the longest pieces,
// asks for a surer prediction.
constexpr std::array<double, kMaxSkippedLevels - 1> kLevelRoundUp{0.3, 0.3, 0.6};
// Room reserved for the pieces up front: what a ramp of the paper's tables needs.
constexpr size_t kExpectedPieces = 64;
// Parameter values at which the ramp's peak acceleration and jerk are sampled for the tolerances.
constexpr int kPeakSamples = 64;

// Σ|cₖ| of each of two polynomials side by side.
template <size_t N>
Lanes sum_abs(const std::array<Lanes, N>& c) {
  Lanes s{0.0, 0.0};
  for (const Lanes& x : c) s += Lanes{std::abs(x[0]), std::abs(x[1])};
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
  /// A bound on |N₁₁| over the parameter range of a piece that failed, made once one of its parts
  /// needs it: looser than a part's own, but shared by all of them.
  struct EnclosingTwelfth {
    double lo = 0.0, hi = 1.0;
    std::optional<double> bound;
  };
  /// The frame of the piece over parameters [lo, hi].
  [[nodiscard]] PieceFrame frame_of(double lo, double hi) const;
  /// Fits the piece into `p`, every coefficient written.
  static void fit(const End& a, const PieceFrame& f, Piece& p);
  /// The error the fit adds to that of interpolating the exact data: its end-data gaps and its
  /// evaluation's rounding.
  [[nodiscard]] static RampErrorBound fit_error(const Piece& piece, const PieceFrame& f);
  /// The piece's whole bound when it is within the tolerances: the interpolation's and the fit's. |N₁₁|
  /// is bounded over the whole ramp first, which most pieces pass with, then over the enclosing
  /// failed piece, and over the piece itself, [lo, hi], only for the rest.
  [[nodiscard]] std::optional<RampErrorBound> certified(const InterpolationBound::PieceBound& interpolation,
                                                        const RampErrorBound& fit, double lo, double hi,
                                                        EnclosingTwelfth& enclosing) const;
  /// How many halvings (1 … kMaxSkippedLevels) bring a failing piece's bound within the tolerances,
  /// its leading terms shrinking like h^(10−j): the piece skips the levels in between, each one
  /// attempt saved. A predicted fraction of a level of kLevelRoundUp or more counts as a whole one.
  [[nodiscard]] int halvings_needed(const InterpolationBound::PieceBound& piece) const;
  /// Whether every part of a bound is within its tolerance (NaN, a piece too short for its numbers,
  /// is not).
  [[nodiscard]] bool within(const RampErrorBound& e) const;
  /// Adds the pieces of [a, b] at `depth`, a part of `enclosing`; false when the ramp needs too many.
  bool add(const End& a, const End& b, int depth, EnclosingTwelfth& enclosing);
  /// The compiled ramp, from the pieces (which it takes).
  [[nodiscard]] CompiledRamp assembled();

  const BezierRamp& ramp_;
  BernsteinPolynomial time_slope_, velocity_slope_;  // dt/du, dv/du
  BernsteinJet velocity_, position_;                 // values of v and ∫ v·dt/du du (t's: interpolation_)
  SlopePair slopes_;                                 // dt/du and dv/du side by side
  InterpolationBound interpolation_;
  AreaWeights area_weights_;
  RampErrorBound tolerance_;
  // skip_at_[L − 2][j]: the leading term j from which a failing piece skips to L levels down, the
  // tolerance times 2^((10 − j)·(L − 1 + kLevelRoundUp[L − 2])).
  std::array<std::array<double, kBoundedOrders>, kMaxSkippedLevels - 1> skip_at_{};
  std::vector<Piece> pieces_;
  /// Where a piece lies: its start time, 1/length and depth.
  struct Span {
    double start = 0.0, inverse_length = 0.0;
    int depth = 0;
  };
  std::vector<Span> spans_;
  RampErrorBound bound_;
};

CompiledRamp::Builder::Builder(const BezierRamp& ramp) : ramp_(ramp) {
  const BezierRamp::ControlPolygon polygon = ramp.control_points();
  const BernsteinPolynomial time(polygon.times), velocity(polygon.velocities);
  time_slope_ = time.derivative();
  velocity_slope_ = velocity.derivative();
  velocity_ = BernsteinJet(velocity, 1);
  position_ = BernsteinJet((velocity * time_slope_).antiderivative(), 1);
  slopes_ = SlopePair(time_slope_, velocity_slope_);
  interpolation_ = InterpolationBound(time, velocity_slope_, ramp.min_time_derivative());
  area_weights_ = area_weights(time_slope_.degree());
  pieces_.reserve(kExpectedPieces);
  spans_.reserve(kExpectedPieces);
  const Peaks peaks = sampled_peaks(ramp);
  tolerance_ = {kCompiledPositionShare * ramp.distance(), kCompiledVelocityShare * ramp.velocity(),
                kCompiledAccelerationShare * peaks.acceleration, kCompiledJerkShare * peaks.jerk};
  const std::array<double, kBoundedOrders> tolerance{tolerance_.position, tolerance_.velocity,
                                                     tolerance_.acceleration, tolerance_.jerk};
  for (int levels = 2; levels <= kMaxSkippedLevels; ++levels) {
    for (size_t j = 0; j < size_t(kBoundedOrders); ++j) {
      const double order = double(kInterpolationOrder - int(j));
      skip_at_[size_t(levels - 2)][j] =
          tolerance[j] * std::exp2(order * (levels - 1 + kLevelRoundUp[size_t(levels - 2)]));
    }
  }
}

std::optional<CompiledRamp> CompiledRamp::Builder::build() {
  EnclosingTwelfth whole_ramp{0.0, 1.0, interpolation_.twelfth_sup()};
  if (!add(end_at(0.0, 0.0), end_at(1.0, ramp_.time()), 0, whole_ramp)) return std::nullopt;
  return assembled();
}

CompiledRamp::Builder::End CompiledRamp::Builder::end_at(double u, double tau) const {
  const BernsteinJet::Point w = BernsteinJet::point(u);
  return {u, tau, interpolation_.time().value(w), position_.value(w), velocity_.value(w)};
}

// A piece is fitted only once the interpolation error of the exact data, but for its |N₁₁| part, is
// within the tolerances; that part is bounded, from the cheapest bound on, only for a fitted piece.
bool CompiledRamp::Builder::add(const End& a, const End& b, int depth, EnclosingTwelfth& enclosing) {
  const double h = b.time - a.time;
  const InterpolationBound::PieceBound piece_bound = interpolation_.on_piece(a.u, b.u, a.time, h);
  if (within(piece_bound.with_twelfth(0.0))) {
    const PieceFrame frame = frame_of(a.u, b.u);
    Piece& piece = pieces_.emplace_back();  // taken back below if its certificate fails
    fit(a, frame, piece);
    if (const auto bound = certified(piece_bound, fit_error(piece, frame), a.u, b.u, enclosing)) {
      if (int(pieces_.size()) > kMaxPieces) return false;
      spans_.push_back({a.time, frame.per_h, depth});
      bound_ = {std::max(bound_.position, bound->position), std::max(bound_.velocity, bound->velocity),
                std::max(bound_.acceleration, bound->acceleration), std::max(bound_.jerk, bound->jerk)};
      return true;
    }
    pieces_.pop_back();
  }
  if (depth == kMaxDepth) return false;
  const int levels =
      std::clamp(halvings_needed(piece_bound), 1, std::min(kMaxSkippedLevels, kMaxDepth - depth));
  const int parts = 1 << levels;
  const double per_part = 1.0 / double(parts);  // exact: a power of two
  // The root's parts share the ramp-wide bound: an expansion over the whole ramp is far looser.
  EnclosingTwelfth here = depth == 0 ? enclosing : EnclosingTwelfth{a.u, b.u, std::nullopt};
  End start = a;
  for (int i = 1; i <= parts; ++i) {
    const double tau = a.tau + (b.tau - a.tau) * double(i) * per_part;
    const End end = i == parts ? b : end_at(ramp_.parameter_at(tau), tau);
    if (!add(start, end, depth + levels, here)) return false;
    start = end;
  }
  return true;
}

std::optional<RampErrorBound> CompiledRamp::Builder::certified(
    const InterpolationBound::PieceBound& interpolation, const RampErrorBound& fit, double lo, double hi,
    EnclosingTwelfth& enclosing) const {
  auto total = [&](double twelfth) {
    const RampErrorBound e = interpolation.with_twelfth(twelfth);
    return RampErrorBound{e.position + fit.position, e.velocity + fit.velocity,
                          e.acceleration + fit.acceleration, e.jerk + fit.jerk};
  };
  // The total grows with the bound on |N₁₁|, so a bound is tried only when it is tighter than the
  // one that failed before it.
  double failed = std::numeric_limits<double>::infinity();
  auto attempt = [&](double twelfth) -> std::optional<RampErrorBound> {
    if (!(twelfth < failed)) return std::nullopt;
    failed = twelfth;
    if (const RampErrorBound e = total(twelfth); within(e)) return e;
    return std::nullopt;
  };
  if (const auto e = attempt(interpolation_.twelfth_sup())) return e;
  if (!enclosing.bound) enclosing.bound = interpolation_.twelfth_bound(enclosing.lo, enclosing.hi);
  if (const auto e = attempt(*enclosing.bound)) return e;
  return attempt(interpolation_.twelfth_bound(lo, hi));
}

// At the ramp's own degree, so that the restriction and the frame's sums unroll.
PieceFrame CompiledRamp::Builder::frame_of(double lo, double hi) const {
  return with_degree(slopes_.degree() + 1, [&](auto ramp_degree) {
    constexpr size_t n = size_t(decltype(ramp_degree)::value) - 1;
    std::array<double, n + 1> tw, vw;
    slopes_.restricted<int(n)>(lo, hi, tw, vw);
    return PieceFrame::of<n>(tw, vw, area_weights_);
  });
}

// The degree-9 Hermite interpolant of the position over the piece. Its end residuals are each formed
// from a quantity as small as the residual itself (docs/method.md §16).
void CompiledRamp::Builder::fit(const End& a, const PieceFrame& f, Piece& p) {
  const double h = f.h;
  const double v0 = a.velocity, a0 = f.start.acceleration, j0 = f.start.jerk, s0 = f.start.snap;
  const double j1 = f.end.jerk, s1 = f.end.snap;
  std::array<double, kD + 1> c{};
  c[1] = v0 * h;
  c[2] = a0 * h * h / 2.0;
  constexpr double kSixth = 1.0 / 6.0, kTwentyFourth = 1.0 / 24.0;
  c[3] = j0 * h * h * h * kSixth;
  c[4] = s0 * h * h * h * h * kTwentyFourth;
  const Residuals r{f.beyond_area - (c[3] + c[4]),
                    h * (f.beyond_slope - h * h * (j0 / 2.0 + h * s0 * kSixth)),
                    h * h * (f.rise_acceleration - h * (j0 + h * s0 / 2.0)), h * h * h * (j1 - j0 - h * s0),
                    h * h * h * h * (s1 - s0)};
  for (size_t i = 0; i < size_t(kEnds); ++i) {
    for (size_t k = 0; k < size_t(kEnds); ++k) c[size_t(kEnds) + i] += kHermiteInverse[i][k] * r[k];
  }
  // Position increments and velocity side by side, then acceleration and jerk, in x-units scaled
  // to time units by powers of 1/h.
  const double per_h = f.per_h, per_h2 = per_h * per_h, per_h3 = per_h2 * per_h;
  p.p0 = a.position;
  for (size_t k = 0; k < size_t(kD); ++k)
    p.position_velocity[k] = Pair{c[k + 1], double(k + 1) * c[k + 1] * per_h};
  for (size_t k = 0; k + 1 < size_t(kD); ++k) {
    const double jerk = k + 3 <= size_t(kD) ? double((k + 3) * (k + 2) * (k + 1)) * c[k + 3] * per_h3 : 0.0;
    p.acceleration_jerk[k] = Pair{double((k + 2) * (k + 1)) * c[k + 2] * per_h2, jerk};
  }
  // The start's own data, exactly as the frame has them.
  p.position_velocity[0][1] = v0;
  p.acceleration_jerk[0] = Pair{a0, j0};
}

int CompiledRamp::Builder::halvings_needed(const InterpolationBound::PieceBound& piece) const {
  const std::array<double, kBoundedOrders>& leading = piece.leading;
  for (int levels = kMaxSkippedLevels; levels > 1; --levels) {
    const auto& at = skip_at_[size_t(levels - 2)];
    for (size_t j = 0; j < size_t(kBoundedOrders); ++j) {
      if (!(leading[j] < at[j])) return levels;  // NaN too
    }
  }
  return 1;
}

bool CompiledRamp::Builder::within(const RampErrorBound& e) const {
  return e.position <= tolerance_.position && e.velocity <= tolerance_.velocity &&
         e.acceleration <= tolerance_.acceleration && e.jerk <= tolerance_.jerk;
}

// The piece's error is that of the exact data's interpolant (the Peano bounds) plus that of the
// polynomial with the fit's end-data gaps: the fit is p₀ + c₁x + c₂x² + R(x), and R is compared with
// H(x) = f − p₀ − v₀hx − a₀h²x²/2, whose end data the frame holds (docs/method.md §16).
RampErrorBound CompiledRamp::Builder::fit_error(const Piece& piece, const PieceFrame& f) {
  const double h = f.h;
  const std::array<double, kEnds> scale{1.0, h, h * h, h * h * h, h * h * h * h};
  const double per_h = f.per_h;
  const std::array<double, kBoundedOrders> inverse_scale{1.0, per_h, per_h * per_h, per_h * per_h * per_h};
  // R's end data in x-units: derivatives 0 … 4 at x = 1, from c₃ … c₉, each beside the sum of its
  // terms' magnitudes (kFalling ≥ 0), for their rounding.
  std::array<Lanes, kEnds> far{};
  for (size_t i = 3; i <= size_t(kD); ++i) {
    const double c = piece.position_velocity[i - 1][0];
    const Lanes term{c, std::abs(c)};
    for (size_t k = 0; k < size_t(kEnds); ++k) far[k] += term * kFalling[k][i];
  }
  const double c3 = piece.position_velocity[2][0], c4 = piece.position_velocity[3][0];
  const double sum_rounding = rounding(double(kD));
  const std::array<double, kEnds> start_gap{
      0.0, 0.0, scale[2] * std::abs(f.start_residual * f.start.per_slope),
      sum_rounding * std::abs(6.0 * c3) + scale[3] * f.start.jerk_rounding,
      sum_rounding * std::abs(24.0 * c4) + scale[4] * f.start.snap_rounding};
  const std::array<double, kEnds> target{f.beyond_area, h * f.beyond_slope, scale[2] * f.rise_acceleration,
                                         scale[3] * f.end.jerk, scale[4] * f.end.snap};
  const std::array<double, kEnds> target_rounding{f.area_rounding, h * f.slope_rounding,
                                                  scale[2] * f.rise_rounding, scale[3] * f.end.jerk_rounding,
                                                  scale[4] * f.end.snap_rounding};
  std::array<double, kEnds> end_gap{};
  for (size_t k = 0; k < size_t(kEnds); ++k)
    end_gap[k] = std::abs(far[k][0] - target[k]) + sum_rounding * far[k][1] + target_rounding[k];

  std::array<double, kBoundedOrders> gaps{};
  for (size_t j = 0; j < size_t(kBoundedOrders); ++j) {
    for (size_t k = 0; k < size_t(kEnds); ++k)
      gaps[j] += start_gap[k] * kBasisBounds[0][k][j] + end_gap[k] * kBasisBounds[1][k][j];
    gaps[j] *= inverse_scale[j];
  }
  // Evaluating the piece: a chain of kD multiply–adds over its coefficients.
  const double evaluation = rounding(double(kD));
  const Pair pv = sum_abs(piece.position_velocity), aj = sum_abs(piece.acceleration_jerk);
  return {gaps[0] + evaluation * (std::abs(piece.p0) + pv[0] + std::abs(piece.position_velocity[0][1]) * h),
          gaps[1] + evaluation * pv[1], gaps[2] + evaluation * aj[0], gaps[3] + evaluation * aj[1]};
}

CompiledRamp CompiledRamp::Builder::assembled() {
  CompiledRamp out;
  const int depth = std::max_element(spans_.begin(), spans_.end(), [](const Span& x, const Span& y) {
                      return x.depth < y.depth;
                    })->depth;
  const int cells = 1 << depth;
  out.cells_.resize(size_t(cells) + 1);
  out.starts_.reserve(spans_.size() + 1);
  auto cell = out.cells_.begin();
  for (size_t i = 0; i < spans_.size(); ++i) {
    const Span& s = spans_[i];
    cell =
        std::fill_n(cell, size_t(1) << (depth - s.depth), Cell{s.start, s.inverse_length, std::uint32_t(i)});
    out.starts_.push_back(s.start);
  }
  *cell = *(cell - 1);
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
