#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "takt/design/central_composite.hpp"
#include "takt/design/design_problem.hpp"
#include "takt/design/pareto.hpp"
#include "takt/design/quintic_jerk_experiment.hpp"
#include "takt/design/response_surface.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/profile/bezier_profile.hpp"
#include "takt/profile/profile.hpp"

namespace takt {

/// The shape box of one ramp in a design: its degree and a [min, max] interval per ratio.
struct RampDesignBounds {
  int degree = 3;
  std::vector<double> ratio_min;  ///< n − 2 values; empty: the defaults
  std::vector<double> ratio_max;
};

/// Default ratio bounds: cubic [3/8, 0.99] (Eq 7: Eq 4 holds above 3/8); quintic the paper's box
/// x3 ∈ [0.16, 0.44], x4 ∈ [0.24, 0.66], x5 ∈ [0.16, 0.44] (Eq 11); higher degrees time ratios in
/// [0.02, 0.98] and velocity ratios in [0, 1].
[[nodiscard]] RampDesignBounds default_ramp_bounds(int degree);

/// The longest ramp a design may have, in motor time constants tc (Eq 7: tc ≤ x1 ≤ 2.5·tc).
inline constexpr double kMaxRampTimeMultiple = 2.5;

/// The move and the limits a design must respect (docs/method.md §2).
struct DesignLimits {
  double distance = 0.0;             ///< S [unit]
  double velocity = 0.0;             ///< v_max, the velocity limit [unit/s]
  double motor_time_constant = 0.0;  ///< tc [s]: tc ≤ ramp time ≤ 2.5·tc
  double acceleration = 0.0;         ///< slip limit while accelerating [unit/s²]
  double deceleration = 0.0;         ///< slip limit while decelerating [unit/s²]
  /// A rotation (distance in rad): the limits bound √(α² + ω⁴), the wafer's acceleration per unit
  /// radius with its centripetal part, along the whole move (the paper checks α alone).
  bool rotary = false;
};

/// A rotation's limit check on a whole profile (time-optimal, trapezoid and shaped candidates): its
/// peak √(α² + ω⁴), sampled this many times per second (their pieces are smooth), over the lower of
/// the two limits; the relative violation, 0 within them or for a linear move.
inline constexpr double kRotaryCheckRate = 2000.0;
[[nodiscard]] double rotary_violation(const Profile& profile, const DesignLimits& limits);

/// A response-surface stand-in for the exact peak jerk of a symmetric design (the paper's quintic
/// design, §2.2): f2 = (x2/x1²)/reference · surface(z), z the ratios in coded units. Peak jerk scales
/// as x2/x1² for a fixed shape, so the surface fitted at x2/x1² = reference carries to any (x1, x2).
struct JerkSurfaceModel {
  ResponseSurface surface;
  std::vector<CodedFactor> factors;  ///< one per accel ratio
  double reference =
      kPaperExperimentVelocity /
      (kPaperExperimentRampTime * kPaperExperimentRampTime);  ///< x2/x1² of the experiment [unit/s³]
};

/// The paper's design problem (§2.3) for a Bezier profile of any degree pair: decision variables
/// x = (x1_acc, x2, accel ratios…[, x1_dec, decel ratios…]), objectives (travel time, peak jerk),
/// constraints cruise ≥ 0, exact peak acceleration/deceleration within the slip limits, t′(u) > 0.
/// A plain struct: the optimizer wrapper alone knows pagmo.
class BezierDesignProblem : public DesignProblem {
 public:
  static constexpr double kInvalidShape = 100.0;

  /// Throws InputError on limits or bounds that leave no design (naming the cause).
  BezierDesignProblem(const DesignLimits& limits, RampDesignBounds accel,
                      std::optional<RampDesignBounds> decel);

  [[nodiscard]] const DesignLimits& limits() const { return limits_; }
  [[nodiscard]] bool asymmetric() const { return decel_.has_value(); }
  [[nodiscard]] const RampDesignBounds& accel_bounds() const { return accel_; }
  [[nodiscard]] const std::optional<RampDesignBounds>& decel_bounds() const { return decel_; }
  [[nodiscard]] std::size_t dimension() const override;
  /// Lower and upper bounds of x.
  [[nodiscard]] std::pair<std::vector<double>, std::vector<double>> bounds() const override;

  /// Replaces the exact peak jerk objective by a fitted surface (symmetric designs only; throws
  /// InputError otherwise). The constraints stay exact.
  void use_jerk_surface(JerkSurfaceModel model);
  [[nodiscard]] bool uses_jerk_surface() const { return jerk_surface_.has_value(); }

  /// Optimises move-and-settle (beyond the paper): f1, f2 from the objective, evaluated on the
  /// feasible candidates' full profiles.
  void use_settling_objective(std::shared_ptr<const SettlingObjective> objective) {
    settling_ = std::move(objective);
  }
  [[nodiscard]] const SettlingObjective* settling_objective() const { return settling_.get(); }
  /// Names of the two objectives (the first columns of pareto.csv).
  [[nodiscard]] std::array<std::string, 2> objective_names() const override;

  [[nodiscard]] DesignEvaluation evaluate(const std::vector<double>& x) const override;
  /// Each ramp too steep for the acceleration or deceleration limit it meets stretched to reach it
  /// (a ramp's accelerations scale as 1/its time), within the box; x where a ramp is invalid. A
  /// move-and-settle design, whose settling valleys lie along the ramp times, keeps them and its
  /// ramps' shapes, and its velocity falls to the highest that keeps every limit (x where none does).
  [[nodiscard]] std::vector<double> repaired(const std::vector<double>& x) const override;
  /// The profile x describes (throws InputError when a ramp is invalid).
  [[nodiscard]] BezierProfile profile(const std::vector<double>& x) const;
  [[nodiscard]] Profile candidate_profile(const std::vector<double>& x) const override {
    return Profile(profile(x));
  }

 private:
  /// evaluate() without the settling objective: the travel time, peak jerk and the limits' violation;
  /// with `limit_share`, the larger of peak acceleration / its limit and peak deceleration / its limit.
  [[nodiscard]] DesignEvaluation evaluate_shape(const std::vector<double>& x,
                                                double* limit_share = nullptr) const;
  [[nodiscard]] std::vector<double> slowed_within_limits(const std::vector<double>& x) const;
  [[nodiscard]] RampShape accel_shape(const std::vector<double>& x) const;
  [[nodiscard]] std::optional<RampShape> decel_shape(const std::vector<double>& x) const;

  DesignLimits limits_;
  RampDesignBounds accel_;
  std::optional<RampDesignBounds> decel_;
  std::optional<JerkSurfaceModel> jerk_surface_;
  std::shared_ptr<const SettlingObjective> settling_;
};

}  // namespace takt
