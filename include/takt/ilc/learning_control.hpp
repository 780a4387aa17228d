#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "takt/profile/profile.hpp"
#include "takt/sim/robot_model.hpp"

namespace takt {

/// Settings of frequency-domain iterative learning control (docs/method.md §6).
struct IlcSettings {
  double gain = 1.0;     ///< learning gain a
  double cutoff = 10.0;  ///< Q-filter cut-off [Hz]
  int iterations = 5;
  /// Throws InputError naming the option at fault.
  void validate() const;
};

/// The zero-phase Q-filter: |L(f)| = 1/√(1 + (f/fc)⁸) (an 8th-order Butterworth magnitude, no phase).
[[nodiscard]] double q_filter(double frequency, double cutoff);

/// One update of the input, U_{k+1} = R + L·[(U_k − R) + a·E_k] with E_k = R − encoder: the filter
/// acts on the learned correction (FFT of the correction and error, zero-padded to twice their
/// length, Eigen's FFT), so the reference's rest-to-rest ends and distance stay as they are. All
/// signals on one grid at `rate` [Hz]. Throws InputError on mismatched lengths or bad settings.
[[nodiscard]] std::vector<double> ilc_update(std::span<const double> reference, std::span<const double> input,
                                             std::span<const double> measured, double rate,
                                             const IlcSettings& settings);

/// max over frequency (to Nyquist) of |L(jω)·(1 − a·G(jω))| for the robot's servo, G the encoder's
/// response to the command: the learning converges where it is < 1.
[[nodiscard]] double ilc_convergence_bound(const RobotModel& robot, const IlcSettings& settings);

/// One iteration's cost.
struct IlcIteration {
  double rms_error = 0.0;               ///< RMS of reference − encoder over the move and window [unit]
  double max_error = 0.0;               ///< [unit]
  std::optional<double> settling_time;  ///< of the residual vibration [s]
};

/// A whole learning run against the simulated robot.
struct IlcRun {
  std::vector<IlcIteration> iterations;  ///< iteration 0 is the plain profile
  bool converged = false;  ///< ran every iteration without diverging and ended below the first error
  std::string status;      ///< "converged", "diverging: …" or "not converged: …"
  double convergence_bound = 0.0;
  std::vector<double> input;  ///< the learned input leaving the last iteration, t = k/rate
};

/// Runs `settings.iterations` updates of the profile's input on the robot and stops early, with a
/// clear status, when the error grows over two iterations.
[[nodiscard]] IlcRun run_ilc(const Profile& profile, const RobotModel& robot, const IlcSettings& settings);

}  // namespace takt
