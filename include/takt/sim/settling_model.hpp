#pragma once

#include <complex>
#include <optional>
#include <utility>
#include <vector>

#include "takt/profile/profile.hpp"
#include "takt/sim/robot_model.hpp"

namespace takt {

/// What the move leaves behind, by the settling model.
struct SettlingPrediction {
  double travel_time = 0.0;  ///< [s]
  /// From the end of the move until the noise-free tip stays within the band; empty when it does
  /// not within the robot's window.
  std::optional<double> settling_time;
  /// The same, without the window's limit: where the residual's envelope falls to the band (≥ the
  /// settling time). A smooth stand-in beyond the window, for optimizers.
  double envelope_settling = 0.0;
  double residual_amplitude = 0.0;  ///< the residual's envelope at the end of the move [mm]
  /// The free response's envelope after the move, Σ |c_k|·e^{Re λ_k·σ}: its terms (|c_k| [mm], Re λ_k [1/s]).
  std::vector<std::pair<double, double>> envelope_terms;
  /// The free response itself, z(σ) = Re Σ c_k·e^{λ_k·σ}: its terms (c_k [mm], λ_k [1/s]).
  std::vector<std::pair<std::complex<double>, std::complex<double>>> free_response;

  /// The residual's envelope σ [s] after the end of the move [mm].
  [[nodiscard]] double envelope(double sigma) const;
  /// Its decay rate there, −d ln(envelope)/dσ [1/s] (0 when the envelope is 0).
  [[nodiscard]] double envelope_decay_rate(double sigma) const;

  /// travel time + settling time, or + the envelope's when not settled within the window.
  [[nodiscard]] double move_and_settle() const {
    return travel_time + settling_time.value_or(envelope_settling);
  }
};

/// A profile's command at the quadrature nodes of its move: shared by every robot variant a robust
/// objective evaluates, as the profile is evaluated once.
struct CommandSamples {
  double travel_time = 0.0;
  double distance = 0.0;
  std::vector<double> time;    ///< nodes τᵢ [s]
  std::vector<double> weight;  ///< Gauss–Legendre weights [s]
  std::vector<State> state;    ///< the command at τᵢ
  /// Pieces: node ranges [piece_first[p], piece_first[p+1]) of equal sub-intervals of length piece_h[p].
  std::vector<std::size_t> piece_first;
  std::vector<double> piece_start, piece_h;
};

/// Samples `profile` for the settling model: pieces between its kinks (ramp ends, jerk switches,
/// shaper impulses), each cut into sub-intervals no longer than a quarter of `shortest_period`, with
/// 8 Gauss–Legendre nodes each.
[[nodiscard]] CommandSamples command_samples(const Profile& profile, double shortest_period);

/// Move-and-settle without time stepping: the robot's servo and arm modes as one continuous LTI
/// system ẋ = A·x + B·u (u the command position and velocity for the P servo, the acceleration for
/// the ideal servo), its state at the end of the move the convolution integral ∫ e^{A(T−τ)}·B·u(τ) dτ
/// (Gauss–Legendre on pieces short against every mode's period, in modal coordinates), and the free
/// response after it in closed form. The band and window are the robot's; the laser noise is not
/// modelled (simulate() has it). Agrees with simulate() on a noise-free robot to its sampling.
class SettlingModel {
 public:
  /// Throws InputError when the robot is invalid or its servo and modes have a defective
  /// (repeated, undamped-coupled) eigenstructure.
  explicit SettlingModel(const RobotModel& robot);

  [[nodiscard]] SettlingPrediction predict(const Profile& profile) const;
  /// From samples made for this model's (or a shorter) shortest period.
  [[nodiscard]] SettlingPrediction predict(const CommandSamples& samples) const;
  [[nodiscard]] const RobotModel& robot() const { return robot_; }
  /// The shortest oscillation period among the system's eigenvalues [s].
  [[nodiscard]] double shortest_period() const { return shortest_period_; }

 private:
  RobotModel robot_;
  bool ideal_ = false;
  std::vector<std::complex<double>> lambda_;  ///< eigenvalues
  std::vector<std::complex<double>> tip_;     ///< C·V: the tip's weight of each modal coordinate
  std::vector<std::complex<double>> input_;   ///< V⁻¹·B, column-major (states × inputs)
  std::vector<std::complex<double>> steady_;  ///< V⁻¹·x∞ per unit of final position (P servo)
  int inputs_ = 1;
  double shortest_period_ = 0.0;  ///< sets the quadrature pieces [s]
};

}  // namespace takt
