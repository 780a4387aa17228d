#pragma once

#include <optional>
#include <span>
#include <vector>

#include "takt/coordinated/move.hpp"

namespace takt {

/// One rest-to-rest segment of one axis of a path: its profile over |target − the axis' position
/// before it|, starting at start_time.
struct PathSegmentSpec {
  double target = 0.0;
  double start_time = 0.0;  ///< [s]
  Profile profile;
  std::optional<MotionLimits> limits;  ///< what a limit-driven kind was made under (for writing it back)
};

/// A path before it is checked: the path file's content (docs/cell-spec.md). An axis without
/// segments stands still at its start.
struct PathSpec {
  PolarPoint start;
  SlipCondition wafer;
  PerAxis<std::vector<PathSegmentSpec>> axes;
  /// The axes' velocities and accelerations at the start: each moving axis' first segment starts
  /// at 0 from that state (a time-optimal profile with boundary states); all 0 for a path from rest.
  EndRates start_rates;
};

/// An R-θ-Z motion whose axes each run a sequence of rest-to-rest segments at their own times (a
/// transfer: r retracts and extends again while θ turns): a value, cheap to share across threads.
class Path {
 public:
  /// Throws InputError naming the segment at fault ("axis.r.segment[1].start_time", …): segments of
  /// one axis out of order or overlapping, a segment that does not move, a profile whose distance is
  /// not the segment's, a radius below 0, a bad wafer; with start rates, an axis that moves at the
  /// start without a first segment at 0 that starts in that state.
  explicit Path(const PathSpec& spec);
  /// The move's axes as one segment each.
  explicit Path(const Move& move);

  [[nodiscard]] double duration() const { return duration_; }  ///< the last segment's end [s]
  [[nodiscard]] const PolarPoint& start() const { return start_; }
  [[nodiscard]] const PolarPoint& target() const { return target_; }
  [[nodiscard]] const SlipCondition& wafer() const { return wafer_; }
  /// The axis' segments in time order, each placed as q = start + scale·p(t − start_time).
  [[nodiscard]] std::span<const AxisMotion> segments(Axis a) const { return axes_[a]; }
  /// Where each segment of the axis ends (exactly its target).
  [[nodiscard]] std::span<const double> segment_targets(Axis a) const { return targets_[a]; }

  /// The state at time t [s]: between and after segments an axis rests where the last one ended.
  [[nodiscard]] MoveState at(double t) const;
  /// One axis' state at t.
  [[nodiscard]] State axis_at(Axis a, double t) const;

  /// The limits each axis moves under at t [s]: those of its segment running then, or of the last
  /// one before t (the first one before it starts); none for an axis without segments or whose
  /// segment has no limits (a Bezier or S-curve profile).
  [[nodiscard]] DriveLimits limits_at(double t) const;
  /// A new move from the path's exact state at t to `target` at rest, synchronized as `sync` says,
  /// within the limits at t (limits_at) lowered as much as the wafer needs (coordinated/replan.hpp,
  /// replan(), which gives the factor too and takes other limits): InputError naming `limits` when
  /// an axis that moves has none.
  [[nodiscard]] Move replan(double t, const PolarPoint& target, Sync sync = Sync::kTime) const;

 private:
  void finish();

  PolarPoint start_;
  PolarPoint target_;
  SlipCondition wafer_;
  PerAxis<std::vector<AxisMotion>> axes_;
  PerAxis<std::vector<double>> targets_;
  PerAxis<std::vector<std::optional<MotionLimits>>> limits_;  ///< each segment's
  double duration_ = 0.0;
};

/// The part of a path within [from, until], from its state at `from`, its times from 0: the segments
/// that run within it (those that run across either end are left out, so cut where none does).
[[nodiscard]] PathSpec path_part(const PathSpec& spec, double from, double until);

/// The segment field of an axis: "axis.r.segment[0]" (counted from 0, as the file reader names tables).
[[nodiscard]] std::string segment_field(Axis a, std::size_t index);

}  // namespace takt
