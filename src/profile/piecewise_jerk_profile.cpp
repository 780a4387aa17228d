#include "takt/profile/piecewise_jerk_profile.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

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
                              Phases{trajectory.duration(), 0.0, 0.0},
                              {0.0, start.velocity, start.acceleration, 0.0},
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
