#pragma once

#include <optional>
#include <string>

#include "takt/choice.hpp"
#include "takt/design/bezier_design.hpp"
#include "takt/design/nsga2_design.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/design/shaped_design.hpp"

namespace takt {

/// A design spec (format in docs/design-spec.md): the move, its limits, the ramp boxes and the
/// optimizer settings.
struct DesignSpec {
  DesignLimits limits;
  RampDesignBounds accel;
  std::optional<RampDesignBounds> decel;
  OptimizerOptions optimizer;
  std::optional<double> radius;  ///< rotary moves: wafer centre radius [mm]; limits are then on α
  /// How an asymmetric design is made: both ramps optimised together ("joint"), or the paper's way
  /// (§4.2: the accel design's knee plus the decel front's design at the same velocity, "paper").
  enum class DecelMethod { kJoint, kPaper } decel_method = DecelMethod::kJoint;
  /// The peak-jerk objective: exact ("exact"), or the paper's pooled response surface of the
  /// quintic experiment ("response-surface", symmetric quintic designs).
  enum class JerkModel { kExact, kResponseSurface } jerk_model = JerkModel::kExact;
  /// What f1 is (beyond the paper): travel time ("jerk": f2 the peak jerk, the paper's design), or
  /// move-and-settle on the robot ("move-and-settle", f2 per `against`).
  enum class Objective { kJerk, kMoveAndSettle } objective = Objective::kJerk;
  /// The kind designed: Bezier ramps (the paper's), a time-optimal S-curve whose limits are the
  /// variables ("time-optimal"), or a trapezoid whose limits are ("trapezoid"); move-and-settle only
  /// for the last two.
  enum class ProfileKind { kBezier, kTimeOptimal, kTrapezoid } profile = ProfileKind::kBezier;
  /// The shapers the base may be composed with (move-and-settle only; "none": today's designs).
  ShaperFamily shaper = ShaperFamily::kNone;
  int impulses = 3;  ///< a general shaper's impulse count (`optimizer.impulses`, 2…4)
  SettlingObjective::Against against = SettlingObjective::Against::kJerk;
  std::optional<std::string> robot_file;  ///< move-and-settle: the robot (the built-in robot when absent)
  std::optional<RobustRange> robust;      ///< move-and-settle over a frequency / damping range
};

/// The names of the design spec's choices, as its keys take them.
inline constexpr Choices<DesignSpec::DecelMethod, 2> kDecelMethods{
    {{"joint", DesignSpec::DecelMethod::kJoint}, {"paper", DesignSpec::DecelMethod::kPaper}}};
inline constexpr Choices<DesignSpec::JerkModel, 2> kJerkModels{
    {{"exact", DesignSpec::JerkModel::kExact},
     {"response-surface", DesignSpec::JerkModel::kResponseSurface}}};
inline constexpr Choices<DesignSpec::Objective, 2> kObjectives{
    {{"jerk", DesignSpec::Objective::kJerk}, {"move-and-settle", DesignSpec::Objective::kMoveAndSettle}}};
inline constexpr Choices<DesignSpec::ProfileKind, 3> kDesignProfileKinds{
    {{"bezier", DesignSpec::ProfileKind::kBezier},
     {"time-optimal", DesignSpec::ProfileKind::kTimeOptimal},
     {"trapezoid", DesignSpec::ProfileKind::kTrapezoid}}};

}  // namespace takt
