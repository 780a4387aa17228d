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
                                           const State& start)
    : start_{start.position, start.velocity, start.acceleration, 0.0}, distance_(distance), phases_(phases) {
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
  max_jump = std::max(max_jump, std::abs(end_acceleration));
  has_steps_ = max_jump > kStepTolerance * max_accel;
  duration_ = end_time;
  require_in_range("travel time", duration_, kTravelTimeRange);
}

PiecewiseJerkProfile PiecewiseJerkProfile::from_moving_start(const JerkTrajectory& trajectory) {
  const double origin = trajectory.start().position;
  std::array<Piece, kMaxSegments> pieces{};
  const auto phases = trajectory.phases();
  assert(phases.size() <= pieces.size());
  for (std::size_t i = 0; i < phases.size(); ++i) {
    State entry = trajectory.phase_entry(i);
    entry.position -= origin;
    pieces[i] = {trajectory.phase_start(i), phases[i].duration, entry};
  }
  const State& s = trajectory.start();
  return PiecewiseJerkProfile(
      trajectory.end().position - origin, std::span<const Piece>(pieces.data(), phases.size()),
      Phases{trajectory.duration(), 0.0, 0.0}, {0.0, s.velocity, s.acceleration, 0.0});
}

State PiecewiseJerkProfile::at(double t) const {
  if (!(t > 0.0)) return start_;
  if (!(t < duration_)) return {distance_, 0.0, 0.0, 0.0};
  int k = count_ - 1;
  while (k > 0 && t < pieces_[size_t(k)].start) --k;
  const Piece& p = pieces_[size_t(k)];
  return advance(p.entry, t - p.start);
}

}  // namespace takt
