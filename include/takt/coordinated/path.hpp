#pragma once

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
};

/// An R-θ-Z motion whose axes each run a sequence of rest-to-rest segments at their own times (a
/// transfer: r retracts and extends again while θ turns): a value, cheap to share across threads.
class Path {
 public:
  /// Throws InputError naming the segment at fault ("axis.r.segment[1].start_time", …): segments of
  /// one axis out of order or overlapping, a segment that does not move, a profile whose distance is
  /// not the segment's, a radius below 0, a bad wafer.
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

 private:
  void finish();

  PolarPoint start_;
  PolarPoint target_;
  SlipCondition wafer_;
  PerAxis<std::vector<AxisMotion>> axes_;
  PerAxis<std::vector<double>> targets_;
  double duration_ = 0.0;
};

/// The part of a path within [from, until], from its state at `from`, its times from 0: the segments
/// that run within it (those that run across either end are left out, so cut where none does).
[[nodiscard]] PathSpec path_part(const PathSpec& spec, double from, double until);

/// The segment field of an axis: "axis.r.segment[0]" (counted from 0, as the file reader names tables).
[[nodiscard]] std::string segment_field(Axis a, std::size_t index);

}  // namespace takt
