#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "takt/profile/bezier_ramp.hpp"
#include "takt/profile/state.hpp"

namespace takt {

/// Bounds on |compiled − exact| over a ramp, in position, velocity, acceleration and jerk.
struct RampErrorBound {
  double position = 0.0;      ///< [unit]
  double velocity = 0.0;      ///< [unit/s]
  double acceleration = 0.0;  ///< [unit/s²]
  double jerk = 0.0;          ///< [unit/s³]
};

/// What a compiled ramp must meet, as shares of the ramp's peaks (docs/valid-ranges.md). The peak
/// acceleration and jerk are the largest of 65 samples over the curve parameter, at most the true
/// peaks, so a share of them is at most that share of the true peak.
inline constexpr double kCompiledPositionShare = 1e-13;      ///< of the ramp distance x1·x2/2
inline constexpr double kCompiledVelocityShare = 1e-11;      ///< of the cruise velocity x2
inline constexpr double kCompiledAccelerationShare = 1e-10;  ///< of the peak |acceleration|
inline constexpr double kCompiledJerkShare = 1e-9;           ///< of the peak |jerk|

/// A Bezier ramp as piecewise polynomials in time (docs/method.md §16): the ramp time is cut into
/// dyadic pieces, each a degree-9 Hermite interpolant of the exact position matching position,
/// velocity, acceleration, jerk and snap at both of its ends (so the compiled motion is as smooth
/// across pieces as the ramp itself). Each piece's error is certified, not sampled: that of
/// interpolating the exact data, by the interpolation's Peano kernel and the ramp's tenth to twelfth
/// time derivatives, plus that of the fit's own rounding, by its end-data gaps. Evaluation is a
/// table lookup and four short polynomial evaluations: no solve for the curve parameter.
class CompiledRamp {
 public:
  static constexpr int kPieceDegree = 9;
  /// Deepest halving of the ramp time: at most 2¹² table cells.
  static constexpr int kMaxDepth = 12;
  /// A ramp that needs more pieces than this stays on the exact solver.
  static constexpr int kMaxPieces = 512;

  /// The compiled form of `ramp` within the shares above, or nullopt when it needs more than
  /// kMaxPieces pieces.
  [[nodiscard]] static std::optional<CompiledRamp> compile(const BezierRamp& ramp);

  /// Where the last in-order evaluation landed: its piece and the piece's time span, so that the
  /// next time in the same piece needs no lookup.
  struct Cursor {
    double start = 0.0;
    double end = -1.0;  // empty until the first evaluation
    double inverse_length = 0.0;
    std::uint32_t piece = 0;
  };

  /// State at time tau into the ramp; at rest before it, cruising after it.
  [[nodiscard]] State at(double tau) const {
    if (!(tau > 0.0)) return {};
    if (!(tau < time_)) return {distance_, velocity_, 0.0, 0.0};
    return at_inside(tau);
  }
  /// State at tau ∈ (0, time], which the caller has checked. The cell carries its piece's start and
  /// 1/length, so the local time is formed while the piece's coefficients load.
  [[nodiscard]] State at_inside(double tau) const {
    // The table has one cell past the last, so that τ·cells rounded up to the end needs no clamp.
    const Cell& c = cells_[size_t(tau * cells_per_second_)];
    return pieces_[c.piece].at((tau - c.start) * c.inverse_length);
  }
  /// Same, for times in order (either direction): the cursor keeps the piece between calls.
  [[nodiscard]] State at_inside(double tau, Cursor& cursor) const {
    if (!(tau >= cursor.start && tau < cursor.end)) [[unlikely]]
      cursor = cursor_at(tau);
    return pieces_[cursor.piece].at((tau - cursor.start) * cursor.inverse_length);
  }

  [[nodiscard]] int piece_count() const { return int(pieces_.size()); }
  /// Start times of the pieces [s], ascending from 0.
  [[nodiscard]] std::vector<double> piece_starts() const;
  /// The certified bound: the largest of the pieces' bounds.
  [[nodiscard]] const RampErrorBound& bound() const { return bound_; }
  /// The tolerances the pieces were built to.
  [[nodiscard]] const RampErrorBound& tolerance() const { return tolerance_; }

 private:
  static constexpr int kD = kPieceDegree;

  /// Two doubles evaluated side by side (SSE2 on x86-64, NEON on AArch64).
  using Pair = double __attribute__((vector_size(16)));

  /// One piece on [start, start + h]: polynomials in x = (τ − start)/h ∈ [0, 1], the derivatives'
  /// coefficients already scaled by 1/h, 1/h², 1/h³, stored in pairs so that two polynomials are
  /// evaluated in one pass: (Δposition/x, velocity), both degree 8, and (acceleration, jerk), degree 7
  /// and 6 (its top coefficient 0).
  struct Piece {
    double p0 = 0.0;  ///< position at the start
    std::array<Pair, kD> position_velocity{};
    std::array<Pair, kD - 1> acceleration_jerk{};

    /// State at the local time x.
    [[nodiscard]] State at(double x) const;
  };
  /// A finest-level cell of the ramp time: the piece it lies in, that piece's start and 1/length.
  struct Cell {
    double start = 0.0;
    double inverse_length = 0.0;
    std::uint32_t piece = 0;
  };
  class Builder;

  [[nodiscard]] Cursor cursor_at(double tau) const;

  std::vector<Piece> pieces_;
  std::vector<double> starts_;  // each piece's start, then the ramp time
  std::vector<Cell> cells_;     // every finest-level cell, and the last again
  double cells_per_second_ = 0.0;
  double time_ = 0.0;
  double distance_ = 0.0;
  double velocity_ = 0.0;
  RampErrorBound bound_;
  RampErrorBound tolerance_;
};

namespace detail {

// Estrin's scheme for a degree-D polynomial: split at the highest power of two, so the dependency
// chain is log₂ D multiply–adds long. pw holds x, x², x⁴, x⁸ (scalars or pairs).
template <int D, class T>
inline T estrin(const T* c, const T* pw) {
  if constexpr (D == 0) {
    return c[0];
  } else if constexpr (D == 1) {
    return c[1] * pw[0] + c[0];
  } else {
    constexpr int kLevel = D >= 8 ? 3 : D >= 4 ? 2 : 1;
    constexpr int kSplit = 1 << kLevel;
    return estrin<D - kSplit>(c + kSplit, pw) * pw[kLevel] + estrin<kSplit - 1>(c, pw);
  }
}

}  // namespace detail

inline State CompiledRamp::Piece::at(double x) const {
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const std::array<Pair, 4> pw{Pair{x, x}, Pair{x2, x2}, Pair{x4, x4}, Pair{x4 * x4, x4 * x4}};
  const Pair pv = detail::estrin<kD - 1>(position_velocity.data(), pw.data());
  const Pair aj = detail::estrin<kD - 2>(acceleration_jerk.data(), pw.data());
  return {x * pv[0] + p0, pv[1], aj[0], aj[1]};
}

}  // namespace takt
