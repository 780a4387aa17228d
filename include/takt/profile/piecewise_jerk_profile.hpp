#pragma once

#include <array>
#include <span>

#include "takt/profile/jerk_trajectory.hpp"
#include "takt/profile/state.hpp"

namespace takt {

/// One stretch of constant jerk, entered at a given acceleration (a trapezoid's acceleration jumps).
struct JerkSegment {
  double duration = 0.0;      ///< [s], ≥ 0
  double acceleration = 0.0;  ///< acceleration at the start of the segment [unit/s²]
  double jerk = 0.0;          ///< [unit/s³]
};

/// Durations of the phases of a move [s]: the speeding up, the cruise, the slowing down, and for a
/// motion from a start outside its limits, the brake before them all.
struct Phases {
  double accel = 0.0;
  double cruise = 0.0;
  double decel = 0.0;
  double brake = 0.0;
};

/// A move made of constant-jerk segments: S-curves, time-optimal jerk-limited profiles and
/// trapezoids, rest to rest; or a motion from any state to any state (a replan's, a move's with
/// boundary states: up to two brake phases before seven). Positions and velocities are integrated
/// exactly from the segments.
class PiecewiseJerkProfile {
 public:
  static constexpr int kMaxSegments = 9;

  /// A segment with its state at entry.
  struct Piece {
    double start = 0.0;  ///< [s]
    double duration = 0.0;
    State entry;
  };

  PiecewiseJerkProfile(double distance, std::span<const JerkSegment> segments, Phases phases);
  /// From pieces whose entry states are already known (a time-optimal profile's, in closed form), so
  /// that no state is integrated from the one before it; pieces of zero duration are dropped. `start`
  /// and `end` are the states before the first piece and after the last (at rest but for a motion
  /// from or to a moving state; the end's position is `distance`).
  PiecewiseJerkProfile(double distance, std::span<const Piece> pieces, Phases phases, const State& start = {},
                       const State& end = {});

  /// The motion of a trajectory from any state to the `target` it reaches, its position counted from
  /// the start's and multiplied by `direction` (±1: as a rest-to-rest profile runs over |Δ|, placed
  /// with the sign of Δ); its end state is the target's exactly.
  [[nodiscard]] static PiecewiseJerkProfile from_trajectory(const JerkTrajectory& trajectory,
                                                            const State& target, double direction = 1.0);

  [[nodiscard]] double duration() const { return duration_; }  ///< [s]
  [[nodiscard]] double distance() const { return distance_; }  ///< [unit]
  /// Does the motion start moving, or end moving (a nonzero velocity or acceleration at its ends)?
  [[nodiscard]] bool starts_moving() const { return start_.velocity != 0.0 || start_.acceleration != 0.0; }
  [[nodiscard]] bool ends_moving() const { return end_.velocity != 0.0 || end_.acceleration != 0.0; }
  /// The states before the first piece and after the last (their jerks 0).
  [[nodiscard]] const State& start_state() const { return start_; }
  [[nodiscard]] const State& end_state() const { return end_; }
  [[nodiscard]] const Phases& phases() const { return phases_; }
  [[nodiscard]] std::span<const Piece> pieces() const { return {pieces_.data(), size_t(count_)}; }
  /// Does the acceleration jump anywhere (start, end or between segments)? Then the jerk is unbounded.
  [[nodiscard]] bool has_acceleration_steps() const { return has_steps_; }

  /// State at time t [s]; before the start at its start state, after the end at its end state (at
  /// rest but for a motion from or to a moving state; a moving start's state at 0 has the first
  /// piece's jerk).
  [[nodiscard]] State at(double t) const;

 private:
  State start_;  ///< at t ≤ 0, its jerk 0
  State end_;    ///< at t ≥ duration(), its jerk 0
  double distance_ = 0.0;
  double duration_ = 0.0;
  Phases phases_;
  std::array<Piece, kMaxSegments> pieces_{};
  int count_ = 0;
  bool has_steps_ = false;
};

/// The state reached after `dt` [s] of constant jerk from `entry`.
[[nodiscard]] inline State advance(const State& entry, double dt) {
  // Multiplied by the reciprocals, not divided: a division's latency dominated building a profile.
  constexpr double kHalf = 0.5, kSixth = 1.0 / 6.0;
  const double j = entry.jerk;
  return {entry.position + dt * (entry.velocity + dt * (entry.acceleration * kHalf + dt * j * kSixth)),
          entry.velocity + dt * (entry.acceleration + dt * j * kHalf), entry.acceleration + dt * j, j};
}

}  // namespace takt
