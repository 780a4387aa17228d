// Synchronizing axes that start or end moving (docs/method.md §28).
#include "state_sync.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "takt/error.hpp"
#include "takt/profile/boundary_profile.hpp"
#include "takt/profile/signed_limits.hpp"
#include "takt/profile/synchronization.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt::detail {
namespace {

// Durations this close are one: time synchronization has converged.
constexpr double kSyncShare = 1e-12;
// A duration some axis cannot take moves the end to the next one; a few such steps at most.
constexpr int kMaxSyncRounds = 16;
// Velocities and accelerations in proportion to the distances to this share (phase sync).
constexpr double kProportionShare = 1e-9;

using Trajectories = PerAxis<std::optional<JerkTrajectory>>;
using Bounds = PerAxis<StateLimits>;

double rounded(double duration, std::optional<double> multiple) {
  return multiple ? rounded_up_duration(duration, *multiple) : duration;
}

// Every axis ends when the slowest does: each the shortest motion at least that long, until no axis
// must take longer (one in a blocked interval moves the end for all).
void synchronize_time(const AxisStates& s, const Bounds& l, std::optional<double> multiple,
                      Trajectories& out) {
  double end = 0.0;
  for (const Axis a : kAllAxes) {
    if (out[a]) end = std::max(end, out[a]->duration());
  }
  end = rounded(end, multiple);
  for (int round = 0; round < kMaxSyncRounds; ++round) {
    double longest = end;
    for (const Axis a : kAllAxes) {
      if (!s.moves[a]) continue;
      out[a] = time_optimal_profile(s.start[a], s.target[a], l[a], end);
      longest = std::max(longest, out[a]->duration());
    }
    if (longest <= end * (1.0 + kSyncShare)) return;
    end = rounded(longest, multiple);
  }
}

// The path parameter's bounds along the line: axis a moves Δ_a·s, so each of its bounds allows s
// that bound divided by Δ_a (mirrored where Δ_a < 0).
StateLimits line_limits(const AxisStates& s, const Bounds& l) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  StateLimits out{kNone, -kNone, kNone, -kNone, kNone};
  for (const Axis a : kAllAxes) {
    const double d = s.target[a].position - s.start[a].position;
    if (d == 0.0) continue;
    const double m = std::abs(d);
    const StateLimits& b = l[a];
    out.v_max = std::min(out.v_max, (d > 0 ? b.v_max : -b.v_min) / m);
    out.v_min = std::max(out.v_min, (d > 0 ? b.v_min : -b.v_max) / m);
    out.a_max = std::min(out.a_max, (d > 0 ? b.a_max : -b.a_min) / m);
    out.a_min = std::max(out.a_min, (d > 0 ? b.a_min : -b.a_max) / m);
    out.j_max = std::min(out.j_max, b.j_max / m);
  }
  return out;
}

double distance(const AxisStates& s, Axis a) {
  return s.target[a].position - s.start[a].position;
}

// The path parameter's state at one end: each axis' velocity and acceleration must be the line's
// (Δ_a·ṡ, Δ_a·s̈), else there is no such line.
State line_state(const AxisStates& s, const PerAxis<State>& end, Axis ref, double position) {
  const double d_ref = distance(s, ref);
  const double rate = end[ref].velocity / d_ref, change = end[ref].acceleration / d_ref;
  double v_scale = 1.0, a_scale = 1.0;
  for (const Axis a : kAllAxes) {
    v_scale = std::max(v_scale, std::abs(end[a].velocity));
    a_scale = std::max(a_scale, std::abs(end[a].acceleration));
  }
  for (const Axis a : kAllAxes) {
    const double d = distance(s, a);
    const bool in_line = std::abs(end[a].velocity - d * rate) <= kProportionShare * v_scale &&
                         std::abs(end[a].acceleration - d * change) <= kProportionShare * a_scale;
    if (!in_line)
      throw InputError(
          "sync: \"phase\" needs every axis' velocity and acceleration at both ends in proportion "
          "to its distance (" +
          axis_field(a) + " is not); use \"time\"");
  }
  return {position, rate, change, 0.0};
}

// One motion of s ∈ [0, 1] along the straight line, placed on every moving axis.
PerAxis<std::optional<AxisMotion>> line_motions(const AxisStates& s, const Bounds& l,
                                                std::optional<double> multiple) {
  Axis ref = Axis::kR;
  for (const Axis a : kAllAxes) {
    if (std::abs(distance(s, a)) > std::abs(distance(s, ref))) ref = a;
  }
  if (distance(s, ref) == 0.0)
    throw InputError("sync: \"phase\" needs a target away from the start (use \"time\")");
  const State from = line_state(s, s.start, ref, 0.0), to = line_state(s, s.target, ref, 1.0);
  const StateLimits bounds = line_limits(s, l);
  JerkTrajectory line = time_optimal_profile(from, to, bounds);
  if (multiple) line = time_optimal_profile(from, to, bounds, rounded(line.duration(), multiple));
  const Profile p(ProfileKind::kTimeOptimal, PiecewiseJerkProfile::from_trajectory(line, to));
  PerAxis<std::optional<AxisMotion>> out;
  for (const Axis a : kAllAxes) {
    if (s.moves[a]) out[a] = AxisMotion{p, s.start[a].position, distance(s, a), 0.0};
  }
  return out;
}

}  // namespace

AxisStates axis_states(const PerAxis<State>& start, const PerAxis<State>& target) {
  AxisStates out;
  for (const Axis a : kAllAxes) {
    out.start[a] = {start[a].position, start[a].velocity, start[a].acceleration, 0.0};
    out.target[a] = {target[a].position, target[a].velocity, target[a].acceleration, 0.0};
    out.moves[a] = start[a].position != target[a].position || start[a].velocity != 0.0 ||
                   start[a].acceleration != 0.0 || target[a].velocity != 0.0 || target[a].acceleration != 0.0;
  }
  return out;
}

PerAxis<std::optional<AxisMotion>> synchronized_motions(const AxisStates& s, const DriveLimits& limits,
                                                        Sync sync, std::optional<double> duration_multiple,
                                                        const PerAxis<double>& offsets) {
  Bounds l;
  for (const Axis a : kAllAxes) {
    if (!s.moves[a]) continue;
    if (!limits[a]) throw InputError("limits: " + axis_field(a) + " moves and has no drive limits");
    l[a] = signed_limits(*limits[a], direction_of(s.start[a], s.target[a]));
  }
  if (sync == Sync::kPhase) return line_motions(s, l, duration_multiple);
  Trajectories t;
  for (const Axis a : kAllAxes) {
    if (!s.moves[a]) continue;
    // Each axis on its own rounds its own duration up (past a blocked multiple, to the next one).
    t[a] = sync == Sync::kNone && duration_multiple
               ? time_optimal_on_multiple(s.start[a], s.target[a], l[a], *duration_multiple)
               : time_optimal_profile(s.start[a], s.target[a], l[a]);
  }
  if (sync == Sync::kTime) synchronize_time(s, l, duration_multiple, t);
  PerAxis<std::optional<AxisMotion>> out;
  for (const Axis a : kAllAxes) {
    if (!t[a]) continue;
    // Placed as a rest-to-rest axis is: its profile runs forwards, with the sign of Δ as its scale.
    const double sign = distance(s, a) < 0.0 ? -1.0 : 1.0;
    const Profile p(ProfileKind::kTimeOptimal,
                    PiecewiseJerkProfile::from_trajectory(*t[a], s.target[a], sign));
    out[a] = AxisMotion{p, s.start[a].position, sign, sync == Sync::kNone ? offsets[a] : 0.0};
  }
  return out;
}

}  // namespace takt::detail
