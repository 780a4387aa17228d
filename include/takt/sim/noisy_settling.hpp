#pragma once

#include <optional>

#include "takt/sim/robot_model.hpp"
#include "takt/sim/settling_model.hpp"

namespace takt {

/// The settling time's mean over the laser's noise, as `takt simulate`'s noisy repeats estimate it
/// (docs/robot-model.md, "Settling"): the tip read at the robot's rate from the end of the move to the
/// end of the window, each reading the noise-free tip of `prediction` plus independent Gaussian
/// noise of σ = `robot.sensor_noise`, settled from the reading after the last one outside the band.
/// Empty when the noise-free tip is still outside the band at the window's end. Continuous in the
/// profile, where the noise-free settling time jumps by half a period when a late peak of the
/// residual crosses the band: what a design's search needs, and what a machine's settling shows.
[[nodiscard]] std::optional<double> mean_noisy_settling(const SettlingPrediction& prediction,
                                                        const RobotModel& robot);

/// Travel time + mean_noisy_settling(), or + the envelope's settling when it is empty.
[[nodiscard]] double mean_noisy_move_and_settle(const SettlingPrediction& prediction,
                                                const RobotModel& robot);

}  // namespace takt
