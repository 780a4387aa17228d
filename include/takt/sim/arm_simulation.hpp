#pragma once

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "takt/coordinated/path.hpp"
#include "takt/kinematics/arm_kinematics.hpp"
#include "takt/sim/arm_model.hpp"

namespace takt {

/// How the modes' frequencies follow the extension within a run: discretized afresh at every step
/// from the r of that step (exact), or taken from a table of discretizations on a grid of r (fast:
/// what a design's search uses; its results are then verified per step).
enum class FrequencyModel { kPerStep, kTabulated };

/// One servo tick of an arm run.
struct ArmSample {
  double t = 0.0;  ///< [s]
  PerAxis<double> command;
  PerAxis<double>
      actual;  ///< each axis as its servo (or, through the linkage, the motors') follows the command
  std::array<double, kDirectionCount> deflection{};  ///< the tip's deflection per direction [mm]
  double deflection_magnitude = 0.0;                 ///< |deflection| [mm]
};

/// What a path does on an arm (docs/cell-spec.md).
struct ArmRun {
  double settle_from = 0.0;  ///< [s]: settling counts from here (the end of the motion)
  /// From settle_from until |deflection| stays within the band, noise-free; none when it does not
  /// within the settling window.
  std::optional<double> settling_time;
  std::array<double, kDirectionCount> residual_peak{};  ///< max |deflection| per direction after settle_from
  double residual_magnitude = 0.0;                      ///< max |deflection vector| after settle_from
  PerAxis<double> max_tracking_error;                   ///< max |command − actual| per axis
  double peak_wafer_acceleration = 0.0;                 ///< of the axes' actual motion [mm/s²]
  double min_slip_margin = std::numeric_limits<double>::infinity();  ///< the same, μ(g + z̈)/|a|
  std::vector<ArmSample> timeseries;                                 ///< filled on request
};

/// An arm discretized at one rate: the servo's exact step and the modes' steps (per step, or a table
/// over [r_lo, r_hi]), and the linkage whose motors the servos drive (polar: the axes themselves).
/// Immutable: one serves runs on many threads.
class ArmDynamics {
 public:
  ArmDynamics(const ArmModel& arm, double rate, FrequencyModel model, double r_lo, double r_hi,
              const Kinematics& kinematics = Kinematics());

  [[nodiscard]] const ArmModel& arm() const { return arm_; }
  [[nodiscard]] const Kinematics& kinematics() const { return kinematics_; }
  [[nodiscard]] double rate() const { return rate_; }

  /// One mode's exact step for input u(τ) = p + q·τ + e·exp(−τ/τm) over a step: the state (d, d′)
  /// advances as x ← Φ·x + Γ·(p, q, e).
  struct ModeStep {
    std::array<double, 4> phi{};
    std::array<double, 6> gamma{};
    double frequency = 0.0;
  };
  [[nodiscard]] ModeStep discretize(std::size_t mode, double frequency) const;
  /// The step of `mode` at extension r: from the table, or nullptr when this arm is discretized per step.
  [[nodiscard]] const ModeStep* tabulated(std::size_t mode, double r) const;
  /// The servo's exact step for a velocity command held over a step: (x, v) ← Φ·(x, v) + Γ·v_c.
  [[nodiscard]] const std::array<double, 6>& servo_step() const { return servo_; }

 private:
  ArmModel arm_;
  Kinematics kinematics_;
  double rate_ = 0.0;
  double r_lo_ = 0.0;
  double spacing_ = 1.0;
  std::vector<std::vector<ModeStep>> table_;  // per mode, per grid radius; empty when per step
  std::array<double, 6> servo_{};
};

/// Runs the path on the arm from t = 0 until the settling window after `settle_from` has passed. The
/// run has settled when the deflection stays inside the band from some tick within the window on: a
/// last tick inside the band while the modes' free-decay envelope is still above it is followed past
/// the window, and any tick outside the band there leaves the run unsettled.
/// Each axis follows its command through the servo; each mode is driven by the wafer acceleration of
/// the axes' actual motion, exact for the servo's own acceleration within a step and first-order
/// hold for the rest (the centripetal and Coriolis terms). On a frog-leg or SCARA arm the servos
/// follow the motors' commands (the path through the inverse kinematics) and r and θ are where the
/// linkage puts the hand: their accelerations are then held first-order within a step.
[[nodiscard]] ArmRun simulate_arm(const Path& path, const ArmDynamics& arm, double settle_from,
                                  bool keep_timeseries = false);

/// A fast upper bound on the settling, for a search: the run is simulated until `tail` after
/// settle_from (the servo has caught up by then), and the rest bounded by the modes' free decay from
/// their states there (each mode's amplitude under exp(−ζωt) at the last extension). Its
/// settling_time is ≥ the simulated one up to the step's rounding; none when the bound leaves the band
/// only after the window.
[[nodiscard]] ArmRun settling_bound(const Path& path, const ArmDynamics& arm, double settle_from,
                                    double tail);

}  // namespace takt
