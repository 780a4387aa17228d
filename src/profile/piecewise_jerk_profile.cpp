#include "takt/profile/piecewise_jerk_profile.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <tuple>
#include <utility>

#include "takt/profile/valid_ranges.hpp"

namespace takt {
namespace {

// An acceleration jump smaller than this share of the largest acceleration is rounding.
constexpr double kStepTolerance = 1e-9;

// The segments as pieces, each entry state integrated from the one before; the rest of the array
// has zero durations, which the pieces' constructor drops.
std::array<PiecewiseJerkProfile::Piece, PiecewiseJerkProfile::kMaxSegments> integrated(
    std::span<const JerkSegment> segments) {
  assert(segments.size() <= size_t(PiecewiseJerkProfile::kMaxSegments));
  std::array<PiecewiseJerkProfile::Piece, PiecewiseJerkProfile::kMaxSegments> pieces{};
  State state;
  double t = 0.0;
  for (size_t i = 0; i < segments.size(); ++i) {
    state.acceleration = segments[i].acceleration;
    state.jerk = segments[i].jerk;
    pieces[i] = {t, segments[i].duration, state};
    state = advance(state, segments[i].duration);
    t += segments[i].duration;
  }
  return pieces;
}

// A trajectory's phases: the brake, then the speeding up until its cruise (a piece at constant
// velocity) or, without one, until its fastest instant, then the slowing down.
Phases trajectory_phases(const JerkTrajectory& trajectory) {
  const auto phases = trajectory.phases();
  Phases out{.brake = trajectory.brake_duration()};
  double fastest = -1.0, fastest_at = out.brake;
  for (std::size_t i = std::size_t(trajectory.brake_phases()); i < phases.size(); ++i) {
    const State& entry = trajectory.phase_entry(i);
    const double start = trajectory.phase_start(i), duration = phases[i].duration;
    if (entry.jerk == 0.0 && entry.acceleration == 0.0 && entry.velocity != 0.0) {
      out.accel = start - out.brake;
      out.cruise = duration;
      out.decel = trajectory.duration() - start - duration;
      return out;
    }
    // The speed's extremes in a piece: its ends, and where the acceleration crosses zero.
    const auto consider = [&](double dt) {
      const double speed = std::abs(advance(entry, dt).velocity);
      if (speed > fastest) std::tie(fastest, fastest_at) = std::pair{speed, start + dt};
    };
    consider(0.0);
    consider(duration);
    if (entry.jerk != 0.0) {
      const double tau = -entry.acceleration / entry.jerk;
      if (tau > 0.0 && tau < duration) consider(tau);
    }
  }
  out.accel = fastest_at - out.brake;
  out.decel = trajectory.duration() - fastest_at;
  return out;
}

}  // namespace

PiecewiseJerkProfile::PiecewiseJerkProfile(double distance, std::span<const JerkSegment> segments,
                                           Phases phases)
    : PiecewiseJerkProfile(distance, integrated(segments), phases) {}

PiecewiseJerkProfile::PiecewiseJerkProfile(double distance, std::span<const Piece> pieces, Phases phases,
                                           const State& start, const State& end)
    : start_{start.position, start.velocity, start.acceleration, 0.0},
      end_{distance, end.velocity, end.acceleration, 0.0},
      distance_(distance),
      phases_(phases) {
  assert(pieces.size() <= size_t(kMaxSegments));
  double end_acceleration = start.acceleration, end_time = 0.0;
  double max_accel = 0.0, max_jump = 0.0;
  for (const Piece& p : pieces) {
    assert(p.duration >= 0.0);
    if (p.duration == 0.0) continue;
    max_jump = std::max(max_jump, std::abs(p.entry.acceleration - end_acceleration));
    max_accel = std::max(max_accel, std::abs(p.entry.acceleration));
    pieces_[size_t(count_++)] = p;
    end_acceleration = p.entry.acceleration + p.duration * p.entry.jerk;
    end_time = p.start + p.duration;
  }
  max_jump = std::max(max_jump, std::abs(end_acceleration - end.acceleration));
  has_steps_ = max_jump > kStepTolerance * max_accel;
  duration_ = end_time;
  require_in_range("travel time", duration_, kTravelTimeRange);
}

PiecewiseJerkProfile PiecewiseJerkProfile::from_trajectory(const JerkTrajectory& trajectory,
                                                           const State& target, double direction) {
  const double origin = trajectory.start().position;
  const auto placed = [&](const State& x) {
    return State{direction * (x.position - origin), direction * x.velocity, direction * x.acceleration,
                 direction * x.jerk};
  };
  std::array<Piece, kMaxSegments> pieces{};
  const auto phases = trajectory.phases();
  assert(phases.size() <= pieces.size());
  for (std::size_t i = 0; i < phases.size(); ++i)
    pieces[i] = {trajectory.phase_start(i), phases[i].duration, placed(trajectory.phase_entry(i))};
  const State start = placed(trajectory.start()), end = placed(target);
  return PiecewiseJerkProfile(end.position, std::span<const Piece>(pieces.data(), phases.size()),
                              trajectory_phases(trajectory), {0.0, start.velocity, start.acceleration, 0.0},
                              {0.0, end.velocity, end.acceleration, 0.0});
}

State PiecewiseJerkProfile::at(double t) const {
  // A moving start's state at 0 is its first piece's, jerk included (what follows it depends on it).
  if (t == 0.0 && count_ > 0 && starts_moving()) return pieces_[0].entry;
  if (!(t > 0.0)) return start_;
  if (!(t < duration_)) return end_;
  int k = count_ - 1;
  while (k > 0 && t < pieces_[size_t(k)].start) --k;
  const Piece& p = pieces_[size_t(k)];
  return advance(p.entry, t - p.start);
}

}  // namespace takt
