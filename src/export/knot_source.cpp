#include "takt/export/knot_source.hpp"

#include <algorithm>
#include <cmath>

#include "takt/coordinated/move.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/profile.hpp"

namespace takt {
namespace {

// Breakpoints closer than this share of the travel time to another or to an end are one.
constexpr double kBreakpointMerge = 1e-12;

// Where knots must sit: the ends of a constant-jerk profile's segments, where its jerk steps and a
// cubic placed across would lose the exact pieces, and for a shaped profile those of every shifted
// copy of its base. A Bezier profile has none: its acceleration is continuous where the ramps meet
// the cruise, and placement may cross there when the interpolation keeps its bounds.
void add_breakpoints(const Profile& p, double shift, std::vector<double>& out) {
  if (const PiecewiseJerkProfile* j = p.piecewise()) {
    for (const auto& piece : j->pieces()) out.push_back(shift + piece.start);
  } else if (const ShapedProfile* s = p.shaped()) {
    const ShaperImpulses& impulses = s->impulses();
    for (int i = 0; i < impulses.count; ++i) {
      const double t = shift + impulses.time[std::size_t(i)];
      out.push_back(t);
      out.push_back(t + s->base().duration());
      add_breakpoints(s->base(), t, out);
    }
  }
}

// Sorted, inside (0, duration), without near-duplicates.
std::vector<double> interior(std::vector<double> times, double duration) {
  std::sort(times.begin(), times.end());
  const double merge = kBreakpointMerge * duration;
  std::vector<double> out;
  for (const double t : times) {
    if (!(t > merge && t < duration - merge)) continue;
    if (out.empty() || t - out.back() > merge) out.push_back(t);
  }
  return out;
}

// The velocity and acceleration range of scale·p(t) for a rest-to-rest profile p.
KnotLane lane_of(std::string name, const Profile& p, double scale) {
  const ProfileMetrics m = compute_metrics(p);
  const double v = scale * m.peak_velocity;
  const double accel = scale * m.peak_acceleration, decel = -scale * m.peak_deceleration;
  return {std::move(name),        std::min(0.0, v),       std::max(0.0, v),
          std::min(accel, decel), std::max(accel, decel), std::abs(scale) * m.peak_jerk};
}

}  // namespace

KnotSource knot_source(const Profile& profile) {
  KnotSource s;
  s.duration = profile.duration();
  s.lanes.push_back(lane_of("position", profile, 1.0));
  std::vector<double> times;
  add_breakpoints(profile, 0.0, times);
  s.breakpoints = interior(std::move(times), s.duration);
  s.acceleration_steps = !std::isfinite(s.lanes[0].peak_jerk);
  s.exact = [profile](double t, std::span<State> out) { out[0] = profile.at(t); };
  s.position_error = [](std::span<const State> exact, std::span<const State> interpolated) {
    return std::abs(interpolated[0].position - exact[0].position);
  };
  return s;
}

KnotSource knot_source(const Move& move) {
  KnotSource s;
  s.duration = move.duration();
  std::vector<Axis> moving;
  std::vector<double> times;
  for (const Axis a : kAllAxes) {
    const AxisMotion* m = move.axis(a);
    if (m == nullptr) continue;
    moving.push_back(a);
    s.lanes.push_back(lane_of(std::string(to_string(a)), m->profile, m->scale));
    times.push_back(m->start_time);
    times.push_back(m->start_time + m->profile.duration());
    add_breakpoints(m->profile, m->start_time, times);
    s.acceleration_steps = s.acceleration_steps || !std::isfinite(s.lanes.back().peak_jerk);
  }
  s.breakpoints = interior(std::move(times), s.duration);
  s.exact = [move, moving](double t, std::span<State> out) {
    const MoveState state = move.at(t);
    for (std::size_t l = 0; l < moving.size(); ++l) out[l] = state.axes[moving[l]];
  };
  // Still axes sit at their start; the wafer centre is (r cos θ, r sin θ, z).
  s.position_error = [start = move.start(), moving](std::span<const State> exact,
                                                    std::span<const State> interpolated) {
    PolarPoint e = start, i = start;
    for (std::size_t l = 0; l < moving.size(); ++l) {
      e[moving[l]] = exact[l].position;
      i[moving[l]] = interpolated[l].position;
    }
    const auto centre = [](const PolarPoint& p) {
      return std::array<double, 3>{p[Axis::kR] * std::cos(p[Axis::kTheta]),
                                   p[Axis::kR] * std::sin(p[Axis::kTheta]), p[Axis::kZ]};
    };
    const auto ce = centre(e), ci = centre(i);
    return std::hypot(ce[0] - ci[0], ce[1] - ci[1], ce[2] - ci[2]);
  };
  return s;
}

}  // namespace takt
