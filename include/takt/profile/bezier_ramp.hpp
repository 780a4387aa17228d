#pragma once

#include <algorithm>
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "takt/math/polynomial.hpp"
#include "takt/profile/ramp_kernel.hpp"
#include "takt/profile/state.hpp"

namespace takt {

/// What a user gives for one ramp of a Bezier profile (docs/method.md §1).
struct RampShape {
  int degree = 3;              ///< odd Bezier degree n ≥ 3
  double time = 0.0;           ///< ramp time x1 [s]
  std::vector<double> ratios;  ///< n − 2 ratios: P₁.x, then P₂.x, P₂.y, P₃.x, P₃.y, … over (x1, x2)
};

/// One point-symmetric Bezier ramp in the (time, velocity) plane, from rest to the cruise velocity.
///
/// Time and velocity are both polynomials in the curve parameter u ∈ [0, 1]; the ramp is valid only
/// while t′(u) > 0. Position is the exact integral ∫ v·t′ du, a polynomial of degree 2n. The
/// polynomials are held in s = u − ½, where their coefficients stay small at any degree.
class BezierRamp {
 public:
  static constexpr int kMinDegree = 3;
  static constexpr int kMaxDegree = 15;
  static constexpr int kMaxRatios = kMaxDegree - 2;

  /// Whether to tabulate the inverse of t(u) for fast evaluation at a time. A ramp built only for
  /// its figures (a design candidate) can skip it: evaluation at a time still works, by a bracketed
  /// Newton solve over the whole ramp.
  enum class TimeTable { kBuild, kSkip };

  /// Validates the shape and throws InputError naming `field` (e.g. "accel") when it is invalid.
  BezierRamp(const RampShape& shape, double velocity, std::string_view field,
             TimeTable table = TimeTable::kBuild);

  [[nodiscard]] int degree() const { return degree_; }
  [[nodiscard]] double time() const { return time_; }                        ///< x1 [s]
  [[nodiscard]] double velocity() const { return velocity_; }                ///< x2 [unit/s]
  [[nodiscard]] double distance() const { return 0.5 * time_ * velocity_; }  ///< [unit]
  [[nodiscard]] std::span<const double> ratios() const { return {ratios_.data(), size_t(degree_ - 2)}; }
  [[nodiscard]] RampShape shape() const;

  /// Control points P₀ … Pₙ.
  struct ControlPolygon {
    std::vector<double> times;       ///< [s]
    std::vector<double> velocities;  ///< [unit/s]
  };
  [[nodiscard]] ControlPolygon control_points() const;

  /// The curve parameter u is the polynomials' variable s plus this.
  static constexpr double kCenter = 0.5;

  [[nodiscard]] const Polynomial& time_polynomial() const { return t_; }      ///< t [s] in s = u − ½
  [[nodiscard]] const Polynomial& velocity_polynomial() const { return v_; }  ///< v [unit/s] in s = u − ½
  /// v″t′ − v′t″ in s = u − ½: the numerator of the jerk (v″t′ − v′t″)/t′³ and of da/du.
  [[nodiscard]] const Polynomial& jerk_numerator() const { return jerk_numerator_; }
  [[nodiscard]] double min_time_derivative() const { return min_dt_; }  ///< min t′(u) over [0, 1] [s]

  /// The parameter u at which the ramp is at time tau ∈ [0, x1] (clamped outside).
  [[nodiscard]] double parameter_at(double tau) const;
  /// Same, starting Newton from `guess` (a warm start when sampling in order).
  [[nodiscard]] double parameter_at(double tau, double guess) const;

  /// State at parameter u, position measured from the start of the ramp.
  [[nodiscard]] State state_at_parameter(double u) const;
  /// State at time tau ∈ [0, x1] into the ramp (the parameter solved exactly, then evaluated).
  /// Inline: it is the sampling loop's whole cost.
  [[nodiscard]] State state_at_time(double tau) const {
    if (!(tau > 0.0 && tau < time_)) return state_at_parameter(tau > 0.0 ? 1.0 : 0.0);
    if (!tabulated()) return state_at_parameter(parameter_at(tau));
    const double x = tau * cells_per_second_;
    const int cell = std::min(int(x), kTableCells - 1);
    return state_in_cell(tau, x - double(cell), cell);
  }
  /// Same, for evaluation in order: the cursor keeps the table cell, so that consecutive times in
  /// one cell skip the cell search and do not depend on one another.
  [[nodiscard]] State state_at_time(double tau, detail::RampCursor& cursor) const {
    if (!(tau > 0.0 && tau < time_)) return state_at_parameter(tau > 0.0 ? 1.0 : 0.0);
    if (!tabulated()) return state_at_parameter(parameter_at(tau));
    if (!(tau >= cursor.cell_start && tau < cursor.cell_end)) {
      const int cell = table_cell(tau);
      cursor = {cell, cell / cells_per_second_,
                cell + 1 == kTableCells ? time_ : (cell + 1) / cells_per_second_};
    }
    return state_in_cell(tau, (tau - cursor.cell_start) * cells_per_second_, cursor.cell);
  }
  /// t(u) [s].
  [[nodiscard]] double time_at(double u) const { return t_(u - kCenter); }
  /// dt/du at u [s].
  [[nodiscard]] double time_derivative(double u) const { return dt_(u - kCenter); }

 private:
  static constexpr int kTableCells = 64;

  // Room for every polynomial of a degree-15 ramp, laid out flat for the evaluation kernel.
  static constexpr int kKernelSize = 162;

  // The constructor's steps, in order.
  void take_shape(const RampShape& shape, const std::string& field);
  void build_polynomials();
  void check_time_runs_forward(const std::string& field);
  void bound_newton_error();
  void build_table();
  [[nodiscard]] bool tabulated() const { return cells_per_second_ > 0.0; }

  /// The state at τ in table cell `cell`, at local time x ∈ [0, 1] within it.
  [[nodiscard]] State state_in_cell(double tau, double x, int cell) const {
    const double guess = table_guess(x, cell);
    State out;
    bool near = false;
    if (degree_ == 3) {
      near = detail::RampKernel<3>::state_near(kernel_.data(), tau, guess, step_tolerance_, out);
    } else if (degree_ == 5) {
      near = detail::RampKernel<5>::state_near(kernel_.data(), tau, guess, step_tolerance_, out);
    }
    return near ? out : state_by_newton(tau, guess, cell);
  }
  [[nodiscard]] int table_cell(double tau) const {
    return std::min(int(tau * cells_per_second_), kTableCells - 1);
  }
  /// A Newton start within ~10⁻¹² of the root: the cell's quintic Hermite at local time x ∈ [0, 1],
  /// by Estrin's scheme (a short dependency chain).
  [[nodiscard]] double table_guess(double x, int cell) const {
    const auto& c = table_guess_[size_t(cell)];
    const double x2 = x * x;
    return detail::madd(x2 * x2, detail::madd(x, c[5], c[4]),
                        detail::madd(x2, detail::madd(x, c[3], c[2]), detail::madd(x, c[1], c[0])));
  }
  [[nodiscard]] State state_by_newton(double tau, double guess, int cell) const;
  /// t(u) = τ from `guess`, bracketed by table cell `cell`.
  [[nodiscard]] double solve(double tau, double guess, int cell) const;
  [[nodiscard]] double solve(double tau, double guess, double lo, double hi) const;

  int degree_ = 3;
  double time_ = 0.0;
  double velocity_ = 0.0;
  std::array<double, kMaxRatios> ratios_{};
  Polynomial t_, dt_, ddt_, v_, dv_, jerk_numerator_, jerk_numerator_slope_, position_;
  double min_dt_ = 0.0;
  double step_tolerance_ = 0.0;    // a Newton step this small leaves an error below rounding
  double cells_per_second_ = 0.0;  // K / x1
  // u at τ = k·x1/K (an exact bracket for any τ in a cell), and per cell the quintic Hermite
  // interpolant of u(τ) in the cell's local time x ∈ [0, 1], power basis.
  std::array<double, kTableCells + 1> table_u_{};
  std::array<std::array<double, 6>, kTableCells> table_guess_{};
  std::array<double, kKernelSize> kernel_{};
};

}  // namespace takt
