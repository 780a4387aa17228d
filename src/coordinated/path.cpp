#include "takt/coordinated/path.hpp"

#include <algorithm>
#include <cmath>

#include "axis_checks.hpp"
#include "takt/error.hpp"
#include "takt/profile/signed_limits.hpp"

namespace takt {
namespace {

using axis_checks::kDistanceAgreement;
using axis_checks::require_finite;
// A segment may start this much before the previous one ends (a time written back from a sum of
// durations).
constexpr double kTimeAgreement = 1e-12;
// A segment within this of a part's ends runs within it (times written back from sums) [s].
constexpr double kPartTolerance = 1e-9;

// A start state is met to the rounding of the profile's own frame (its rates multiplied by ±1).
constexpr double kStartAgreement = 1e-12;

void check_segment(Axis a, std::size_t i, const PathSegmentSpec& s, double from, double previous_end) {
  const std::string field = segment_field(a, i);
  require_finite(field + ".target", s.target);
  require_finite(field + ".start_time", s.start_time);
  if (s.start_time < 0.0)
    throw InputError(field + ".start_time must be >= 0 (got " + format_number(s.start_time) + ")");
  if (s.start_time < previous_end - kTimeAgreement * std::max(1.0, previous_end))
    throw InputError(field + ".start_time " + format_number(s.start_time) +
                     " overlaps the axis' previous segment, which ends at " + format_number(previous_end));
  const double delta = std::abs(s.target - from);
  if (delta == 0.0 && s.profile.rest_to_rest())
    throw InputError(field + ".target equals the axis' position before it (" + format_number(from) +
                     "): a segment must move");
  if (std::abs(s.profile.distance() - delta) > kDistanceAgreement * delta)
    throw InputError(
        field + ": the profile's distance must be |target − previous position| = " + format_number(delta));
  if (a == Axis::kR && s.target < 0.0)
    throw InputError(field + ".target must be >= 0 (a radius from the rotation axis; got " +
                     format_number(s.target) + ")");
}

// The direction the axis' segment runs in (±1), and for the first segment of an axis moving at the
// start, that it starts at 0 in the path's start state; only a first segment may start moving.
double segment_direction(Axis a, std::size_t i, const PathSegmentSpec& s, double from,
                         const EndRates& rates) {
  const State start{from, i == 0 ? rates.velocity[a] : 0.0, i == 0 ? rates.acceleration[a] : 0.0, 0.0};
  const double direction = direction_of(start, State{s.target, 0.0, 0.0, 0.0});
  const std::string field = segment_field(a, i);
  if (start.velocity == 0.0 && start.acceleration == 0.0) {
    if (!s.profile.rest_to_rest())
      throw InputError(field +
                       ": its profile starts moving; only an axis' first segment may, from the "
                       "path's [start] rates");
    return direction;
  }
  if (s.start_time != 0.0)
    throw InputError(field + ".start_time must be 0: the axis moves at the path's start (got " +
                     format_number(s.start_time) + ")");
  const State own = s.profile.start_state();
  const double scale = std::max({1.0, std::abs(start.velocity), std::abs(start.acceleration)});
  if (std::abs(direction * own.velocity - start.velocity) > kStartAgreement * scale ||
      std::abs(direction * own.acceleration - start.acceleration) > kStartAgreement * scale)
    throw InputError(field + ": its profile does not start in the path's start state (start." +
                     std::string(to_string(a)) + "_velocity, _acceleration)");
  return direction;
}

// An axis that moves at the start must have a segment to run it.
void require_first_segments(const PathSpec& spec) {
  for (const Axis a : kAllAxes) {
    if (!spec.axes[a].empty()) continue;
    if (spec.start_rates.velocity[a] != 0.0 || spec.start_rates.acceleration[a] != 0.0)
      throw InputError("start." + std::string(to_string(a)) +
                       "_velocity: the axis moves at the start and has no segment to continue it");
  }
}

}  // namespace

std::string segment_field(Axis a, std::size_t index) {
  return axis_field(a) + ".segment[" + std::to_string(index) + "]";
}

Path::Path(const PathSpec& spec) : start_(spec.start), target_(spec.start), wafer_(spec.wafer) {
  validate_ends(MoveSpec{spec.start, spec.start, Sync::kNone, spec.wafer, {}});
  require_first_segments(spec);
  for (const Axis a : kAllAxes) {
    double position = spec.start[a];
    double end = 0.0;
    for (std::size_t i = 0; i < spec.axes[a].size(); ++i) {
      const PathSegmentSpec& s = spec.axes[a][i];
      check_segment(a, i, s, position, end);
      const double direction = segment_direction(a, i, s, position, spec.start_rates);
      axes_[a].push_back(AxisMotion{s.profile, position, direction, s.start_time});
      targets_[a].push_back(s.target);
      limits_[a].push_back(s.limits);
      position = s.target;
      end = s.start_time + s.profile.duration();
    }
  }
  finish();
}

Path::Path(const Move& move) : start_(move.start()), target_(move.start()), wafer_(move.wafer()) {
  for (const Axis a : kAllAxes) {
    if (const AxisMotion* m = move.axis(a)) {
      axes_[a].push_back(*m);
      targets_[a].push_back(move.target()[a]);
      limits_[a].push_back(move.limits()[a]);
    }
  }
  finish();
}

void Path::finish() {
  for (const Axis a : kAllAxes) {
    if (!targets_[a].empty()) target_[a] = targets_[a].back();
    for (const AxisMotion& m : axes_[a]) duration_ = std::max(duration_, m.start_time + m.profile.duration());
  }
}

State Path::axis_at(Axis a, double t) const {
  const std::vector<AxisMotion>& segments = axes_[a];
  // The last segment started by t (a path has a few segments per axis).
  std::size_t k = segments.size();
  while (k > 0 && segments[k - 1].start_time > t) --k;
  if (k == 0) return {start_[a], 0.0, 0.0, 0.0};
  const AxisMotion& m = segments[k - 1];
  // The end computed as duration() computes it: at the path's end exactly on the target, at rest
  // but for a move's moving end.
  if (!(t < m.start_time + m.profile.duration())) {
    const PiecewiseJerkProfile* p = m.profile.piecewise();
    if (p == nullptr || !p->ends_moving()) return {targets_[a][k - 1], 0.0, 0.0, 0.0};
    const State e = p->at(p->duration());
    return {targets_[a][k - 1], m.scale * e.velocity, m.scale * e.acceleration, 0.0};
  }
  const State p = m.profile.at(t - m.start_time);
  return {m.start + m.scale * p.position, m.scale * p.velocity, m.scale * p.acceleration, m.scale * p.jerk};
}

DriveLimits Path::limits_at(double t) const {
  DriveLimits out;
  for (const Axis a : kAllAxes) {
    const std::vector<AxisMotion>& segments = axes_[a];
    if (segments.empty()) continue;
    std::size_t k = segments.size() - 1;
    while (k > 0 && segments[k].start_time > t) --k;
    out[a] = limits_[a][k];
  }
  return out;
}

MoveState Path::at(double t) const {
  const State r = axis_at(Axis::kR, t);
  const State th = axis_at(Axis::kTheta, t);
  const State z = axis_at(Axis::kZ, t);
  return move_state_of({{r, th, z}});
}

PathSpec path_part(const PathSpec& spec, double from, double until) {
  const Path path(spec);
  PathSpec out;
  out.wafer = spec.wafer;
  const MoveState at = path.at(from);
  for (const Axis a : kAllAxes) {
    out.start[a] = at.axes[a].position;
    // A part from the path's start keeps its start rates where it keeps the first segment.
    const bool from_start = from <= kPartTolerance && !spec.axes[a].empty() &&
                            spec.axes[a].front().profile.duration() <= until + kPartTolerance;
    if (from_start) {
      out.start_rates.velocity[a] = spec.start_rates.velocity[a];
      out.start_rates.acceleration[a] = spec.start_rates.acceleration[a];
    }
    for (const PathSegmentSpec& s : spec.axes[a]) {
      if (s.start_time >= from - kPartTolerance &&
          s.start_time + s.profile.duration() <= until + kPartTolerance) {
        PathSegmentSpec moved = s;
        moved.start_time = std::max(0.0, s.start_time - from);
        out.axes[a].push_back(moved);
      }
    }
  }
  return out;
}

}  // namespace takt
