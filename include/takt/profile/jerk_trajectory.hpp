#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "takt/profile/state.hpp"

namespace takt {

/// A stretch of constant jerk.
struct JerkPhase {
  double duration = 0.0;  ///< [s], ≥ 0
  double jerk = 0.0;      ///< [unit/s³]
};

/// A motion from any state made of constant-jerk phases: first the brake that brings a start outside
/// the limits back inside them (at most two phases), then up to seven phases to the target. The
/// states are integrated exactly from the start; past the end the target's acceleration is held at
/// zero jerk (its velocity then too, when that acceleration is 0), as an online generator does.
class JerkTrajectory {
 public:
  static constexpr int kMaxBrakePhases = 2;
  static constexpr int kMaxPhases = kMaxBrakePhases + 7;

  /// At rest at position 0, of duration 0.
  JerkTrajectory() = default;
  /// The phases in order, the first `brake_phases` of them the brake; phases of zero duration are
  /// dropped.
  JerkTrajectory(const State& start, std::span<const JerkPhase> phases, int brake_phases);
  /// The same with each phase's entry acceleration where it is known exactly (a hold at a limit, a
  /// cruise at zero): NaN integrates it from the phase before. A long hold or cruise then does not
  /// carry a rounding-level acceleration into the position.
  JerkTrajectory(const State& start, std::span<const JerkPhase> phases, int brake_phases,
                 std::span<const double> entry_accelerations);

  [[nodiscard]] double duration() const { return times_[size_t(count_)]; }              ///< [s]
  [[nodiscard]] double brake_duration() const { return times_[size_t(brake_count_)]; }  ///< [s]
  [[nodiscard]] std::span<const JerkPhase> phases() const { return {phases_.data(), size_t(count_)}; }
  [[nodiscard]] int brake_phases() const { return brake_count_; }
  [[nodiscard]] const State& start() const { return entry_[0]; }
  /// The state at the end, its jerk 0.
  [[nodiscard]] State end() const { return at(duration()); }

  /// State at time t [s] from the start; before it the start state, past the end the held target.
  [[nodiscard]] State at(double t) const;
  /// The state phase i starts at (its jerk the phase's), and when [s]; i < phases().size().
  [[nodiscard]] const State& phase_entry(std::size_t i) const { return entry_[i]; }
  [[nodiscard]] double phase_start(std::size_t i) const { return times_[i]; }

 private:
  std::array<JerkPhase, kMaxPhases> phases_{};
  std::array<State, kMaxPhases + 1> entry_{};   ///< each phase's entry state, its jerk the phase's
  std::array<double, kMaxPhases + 1> times_{};  ///< each phase's start, then the end [s]
  int count_ = 0;
  int brake_count_ = 0;
};

}  // namespace takt
