#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "takt/choice.hpp"
#include "takt/physics/slip.hpp"
#include "takt/physics/wafer.hpp"
#include "takt/physics/wafer_acceleration.hpp"
#include "takt/profile/motion_limits.hpp"
#include "takt/profile/profile.hpp"

namespace takt {

/// The axes of a polar R-θ-Z robot: radius r [mm], angle θ [rad], height z [mm] (positive up).
enum class Axis { kR, kTheta, kZ };
inline constexpr std::size_t kAxisCount = 3;
inline constexpr Choices<Axis, kAxisCount> kAxes{{{"r", Axis::kR}, {"theta", Axis::kTheta}, {"z", Axis::kZ}}};
inline constexpr std::array<Axis, kAxisCount> kAllAxes{Axis::kR, Axis::kTheta, Axis::kZ};

/// How the axes of a move are timed together (docs/method.md §13, the usual motion-library meanings): `time`
/// — every axis ends when the slowest does; `phase` — one normalized profile for all, so the move is a
/// straight line in (r, θ, z); `none` — each axis on its own profile from its own offset.
enum class Sync { kTime, kPhase, kNone };
inline constexpr Choices<Sync, 3> kSyncs{
    {{"time", Sync::kTime}, {"phase", Sync::kPhase}, {"none", Sync::kNone}}};

/// A value per axis, indexed by Axis.
template <class T>
struct PerAxis {
  std::array<T, kAxisCount> values{};
  [[nodiscard]] T& operator[](Axis a) { return values[std::size_t(a)]; }
  [[nodiscard]] const T& operator[](Axis a) const { return values[std::size_t(a)]; }
};

/// A pose of the wafer centre: r [mm] from the rotation axis, θ [rad], z [mm].
using PolarPoint = PerAxis<double>;

/// What holds the wafer: static friction on the blade, kept with a safety factor.
struct SlipCondition {
  double friction_coefficient = Wafer{}.friction_coefficient;
  double safety_factor = kDefaultSafetyFactor;
  double gravity = kStandardGravityMm;  ///< [mm/s²]
  /// μ·g/SF: the horizontal acceleration allowed on a level, unaccelerated blade [mm/s²].
  [[nodiscard]] double slip_limit() const { return friction_coefficient * gravity / safety_factor; }
};

/// One axis as a move file gives it: its profile over |target − start| (any kind, rest to rest), the
/// limits a limit-driven kind was made under (for synchronizing it), and its start offset.
struct AxisSpec {
  Profile profile;
  std::optional<MotionLimits> limits;
  double offset = 0.0;  ///< [s] after the move's start; sync = none only
};

/// The axes' velocities and accelerations at one end of a move; all 0 (at rest) unless the move
/// starts or ends moving (docs/move-spec.md, "Boundary states").
struct EndRates {
  PolarPoint velocity;      ///< [mm/s, rad/s, mm/s]
  PolarPoint acceleration;  ///< [mm/s², rad/s², mm/s²]
  [[nodiscard]] bool at_rest() const {
    for (const Axis a : kAllAxes) {
      if (velocity[a] != 0.0 || acceleration[a] != 0.0) return false;
    }
    return true;
  }
};

/// A coordinated move before synchronization: the file's content (docs/move-spec.md).
struct MoveSpec {
  PolarPoint start;
  PolarPoint target;
  Sync sync = Sync::kTime;
  SlipCondition wafer;
  PerAxis<std::optional<AxisSpec>> axes;  ///< none for an axis that stands still
  /// Round the synchronized travel time up to a whole multiple of this [s] (a controller's cycle);
  /// with sync = "none" each axis' own travel time.
  std::optional<double> duration_multiple;
  EndRates start_rates;
  EndRates target_rates;
  /// Does an end move? Then every moving axis runs the shortest motion between its boundary states
  /// (time-optimal axes only), synchronized from those states (docs/method.md §28).
  [[nodiscard]] bool moving_ends() const { return !start_rates.at_rest() || !target_rates.at_rest(); }
};

/// Throws InputError naming start.*, target.* or wafer.* when a move's ends or wafer are invalid
/// (a radius below 0, a non-finite coordinate, μ ≤ 0, SF < 1): what Move checks before its axes.
void validate_ends(const MoveSpec& spec);

/// One moving axis after synchronization: q(t) = start + scale·p(t − start_time), scale = ±1 for
/// its own profile, Δ/|Δ_ref| when it follows the normalized phase profile.
struct AxisMotion {
  Profile profile;
  double start = 0.0;
  double scale = 1.0;
  double start_time = 0.0;  ///< [s]
};

/// The state of every axis at one instant (absolute positions, signed rates) and the wafer's
/// horizontal acceleration.
struct MoveState {
  PerAxis<State> axes;
  WaferAcceleration wafer;
};

/// The instant of these axis states: the wafer's acceleration on the polar arm from r and θ.
[[nodiscard]] inline MoveState move_state_of(const PerAxis<State>& axes) {
  const State& r = axes[Axis::kR];
  const State& th = axes[Axis::kTheta];
  return {axes, wafer_acceleration({r.position, r.velocity, r.acceleration, th.velocity, th.acceleration})};
}

/// Each axis' drive limits where they are known (none for an axis without them: a Bezier one).
using DriveLimits = PerAxis<std::optional<MotionLimits>>;

/// A synchronized R-θ-Z move, rest to rest (or, replanned, from a moving start to rest): a value,
/// cheap to share across threads.
class Move {
 public:
  /// Synchronizes the axes as `spec.sync` says. Throws InputError naming the key at fault ("sync",
  /// "axis.theta.offset", "start.r", "wafer.safety_factor", …) when the spec cannot be synchronized.
  explicit Move(const MoveSpec& spec);
  /// A move whose axes are synchronized already (a replan's, coordinated/replan.hpp): each moving
  /// axis' motion from `start` to `target`, and the limits it keeps.
  Move(const PolarPoint& start, const PolarPoint& target, Sync sync, const SlipCondition& wafer,
       const PerAxis<std::optional<AxisMotion>>& axes, const DriveLimits& limits);

  [[nodiscard]] double duration() const { return duration_; }  ///< [s]
  [[nodiscard]] Sync sync() const { return sync_; }
  [[nodiscard]] const PolarPoint& start() const { return start_; }
  [[nodiscard]] const PolarPoint& target() const { return target_; }
  [[nodiscard]] const SlipCondition& wafer() const { return wafer_; }
  /// The limits each limit-driven axis was made under (a replan keeps them); none for the others.
  [[nodiscard]] const DriveLimits& limits() const { return limits_; }
  /// The axis' motion, or nullptr when it stands still.
  [[nodiscard]] const AxisMotion* axis(Axis a) const { return axes_[a] ? &*axes_[a] : nullptr; }
  /// The axis' motion as a list of segments: none or one (what a path has several of).
  [[nodiscard]] std::span<const AxisMotion> segments(Axis a) const {
    return axes_[a] ? std::span<const AxisMotion>(&*axes_[a], 1) : std::span<const AxisMotion>{};
  }

  /// A new move from this one's exact state at t [s] to `target` at rest, synchronized as this one,
  /// within this move's own limits lowered as much as the wafer needs (coordinated/replan.hpp,
  /// replan(), which gives the factor too): InputError naming `limits` when a moving axis has none
  /// (a Bezier axis; replan() takes them).
  [[nodiscard]] Move replan(double t, const PolarPoint& target) const;

  /// The state at time t [s]; before the start every axis is at its start state (at rest but for a
  /// replan's moving start), after the end at rest.
  [[nodiscard]] MoveState at(double t) const {
    constexpr auto kR = std::size_t(Axis::kR), kTheta = std::size_t(Axis::kTheta), kZ = std::size_t(Axis::kZ);
    const State r = lane_state(lanes_[kR], kR, t);
    const State th = lane_state(lanes_[kTheta], kTheta, t);
    const State z = lane_state(lanes_[kZ], kZ, t);
    return move_state_of({{r, th, z}});
  }

 private:
  /// One axis laid out for at(t), side by side with the others (a Profile may hold a large Bezier
  /// table, and a call per axis costs more than the arithmetic). A constant-jerk axis is a table of
  /// its pieces, each position cubic already placed (start + scale·p) as c0 + c1·dt + c2·dt² + c3·dt³.
  struct Lane {
    static constexpr std::size_t kPieces = PiecewiseJerkProfile::kMaxSegments;
    bool tabulated = false;
    double start = 0.0;
    double target = 0.0;
    double scale = 1.0;
    double start_time = 0.0;
    double end_time =
        0.0;       ///< start_time + the profile's duration (0 for a still axis: always at its target)
    State before;  ///< the state up to start_time: at rest at `start` but for a moving start
    State after;   ///< the state from end_time on: at rest at `target` but for a moving end
    std::array<double, kPieces> piece_start{};  ///< +∞ past the last piece
    std::array<std::array<double, 4>, kPieces> cubic{};
  };

  [[nodiscard]] State lane_state(const Lane& lane, std::size_t i, double t) const {
    const double local = t - lane.start_time;
    if (!(local > 0.0)) return lane.before;
    // At the end exactly at the target, whatever the rounding of start + scale·distance.
    if (!(t < lane.end_time)) return lane.after;
    if (lane.tabulated) {
      std::size_t k = 0;  // the last piece started by `local`, counted without branches
      for (std::size_t n = 1; n < Lane::kPieces; ++n) k += std::size_t(local >= lane.piece_start[n]);
      const auto& c = lane.cubic[k];
      const double dt = local - lane.piece_start[k];
      const double dt2 = dt * dt;  // Estrin's scheme: shorter dependency chains than Horner's
      return {(c[0] + c[1] * dt) + dt2 * (c[2] + c[3] * dt), (c[1] + 2.0 * c[2] * dt) + 3.0 * c[3] * dt2,
              2.0 * c[2] + 6.0 * c[3] * dt, 6.0 * c[3]};
    }
    const State p = axes_.values[i]->profile.at(local);
    return {lane.start + lane.scale * p.position, lane.scale * p.velocity, lane.scale * p.acceleration,
            lane.scale * p.jerk};
  }
  void lay_out_lanes();
  void build_from_states(const MoveSpec& spec);

  PolarPoint start_;
  PolarPoint target_;
  Sync sync_ = Sync::kTime;
  SlipCondition wafer_;
  PerAxis<std::optional<AxisMotion>> axes_;
  DriveLimits limits_;
  std::array<Lane, kAxisCount> lanes_{};
  double duration_ = 0.0;
};

/// "r", "theta", "z".
[[nodiscard]] inline std::string_view to_string(Axis a) {
  return name_of(kAxes, a);
}

/// The key of an axis' table in a move file: "axis.r", "axis.theta", "axis.z".
[[nodiscard]] inline std::string axis_field(Axis a) {
  return "axis." + std::string(to_string(a));
}

}  // namespace takt
