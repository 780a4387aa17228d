#pragma once

#include <array>
#include <span>
#include <vector>

#include "takt/calibration/calibration_data.hpp"
#include "takt/calibration/robot_parameter.hpp"
#include "takt/sim/robot_model.hpp"
#include "takt/sim/settling_model.hpp"

namespace takt::calibration {

/// The sensors a calibration weighs, each with its own noise estimated from its residuals. (A
/// settling-time run is weighed by its own stated uncertainty.)
enum class Channel { kEncoder, kLaser, kAccelerometer, kImpact };
inline constexpr std::size_t kChannelCount = 4;

/// 1/σ per channel: what turns a residual into a standard normal one.
using ChannelWeights = std::array<double, kChannelCount>;

/// The robot with the free parameters at x, each held within the values the robot file allows
/// (the numerical derivative's probes may step just past a bound).
[[nodiscard]] RobotModel robot_at(const RobotModel& base, const std::vector<RobotParameter>& free,
                                  std::span<const double> x);

/// A run's residuals (model − measured), unweighted, per channel it logged: the time series of the
/// encoder, laser and accelerometer; or for a settling-time run, the one settling residual in
/// seconds, log(envelope(t_measured)/band) over the envelope's decay rate there.
struct RunResiduals {
  std::vector<double> encoder, laser, accelerometer;
  std::vector<double> settling;
};

/// A settling-time run's command sampled once for the settling model, good for every robot whose
/// shortest period is at least `period` (so that a fit does not resample it at each evaluation).
struct SettlingSamples {
  double period = 0.0;  ///< [s]
  CommandSamples samples;
};
/// Samples for robots down to `share` of `robot`'s shortest period.
[[nodiscard]] SettlingSamples settling_samples(const Profile& profile, const RobotModel& robot, double share);

[[nodiscard]] RunResiduals run_residuals(const CalibrationRun& run, const RobotModel& robot,
                                         const SettlingSamples* cached = nullptr);

/// An impact's free decay, from its largest deflection on: (time since then [s], deflection).
struct FreeDecay {
  std::vector<double> tau;
  std::vector<double> z;
};
[[nodiscard]] FreeDecay free_decay(const ImpactRecord& record);

/// The decay's residuals against the first mode's damped oscillation plus an offset, its amplitude,
/// phase and offset fitted linearly (variable projection).
[[nodiscard]] std::vector<double> impact_residuals(const FreeDecay& decay, const RobotModel& robot);

/// The number of residuals a run contributes: one per logged sample and channel, or one settling time.
[[nodiscard]] int residual_count(const CalibrationRun& run);

/// Writes the run's weighted residuals to `out` (residual_count of them).
void weigh(const RunResiduals& r, const CalibrationRun& run, const ChannelWeights& w, double* out);

}  // namespace takt::calibration
