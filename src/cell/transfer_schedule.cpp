#include "transfer_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "takt/design/move_scaling.hpp"
#include "takt/math/bisection.hpp"
#include "takt/profile/synchronization.hpp"

namespace takt {
namespace {

// The time a segment reaches a position is bisected to this share of its duration.
constexpr double kTimeShare = 1e-14;
constexpr int kMaxHalvings = 200;

// A segment placed on its axis: its profile, where it starts and ends, and when it starts.
struct Placed {
  std::optional<Profile> profile;  // none: the segment does not move
  double from = 0.0;
  double to = 0.0;
  double start_time = 0.0;
  [[nodiscard]] double duration() const { return profile ? profile->duration() : 0.0; }
  [[nodiscard]] double end_time() const { return start_time + duration(); }
  // The first time after its start at which the segment has covered `travelled` (0 before it moves).
  [[nodiscard]] double time_to_cover(double travelled) const {
    if (!profile || !(travelled > 0.0)) return 0.0;
    if (travelled >= profile->distance()) return profile->duration();
    const auto short_of = [&](double t) { return profile->at(t).position < travelled; };
    return bisect(Bracket{0.0, profile->duration()}, short_of, kMaxHalvings, kTimeShare * profile->duration())
        .hi;
  }
};

Placed placed(double from, double to, const MotionLimits& limits) {
  Placed p{std::nullopt, from, to, 0.0};
  if (to != from) p.profile = limit_driven_profile(ProfileKind::kTimeOptimal, std::abs(to - from), limits);
  return p;
}

std::array<Placed, kTravelSegments> segments_of(const TransferLeg& leg, const TransferShape& shape) {
  const auto limits = [&](TravelSegment s) { return shape.limits[std::size_t(s)]; };
  return {placed(leg.start[Axis::kR], shape.retract_radius, limits(TravelSegment::kRetract)),
          placed(leg.start[Axis::kTheta], leg.theta_target, limits(TravelSegment::kTurn)),
          placed(leg.start[Axis::kZ], leg.z_clear, limits(TravelSegment::kHeight)),
          placed(shape.retract_radius, leg.to.radius, limits(TravelSegment::kExtend))};
}

PathSpec path_of(const TransferLeg& leg, const SlipCondition& wafer,
                 const std::array<Placed, kTravelSegments>& s,
                 const std::array<MotionLimits, kTravelSegments>& limits) {
  PathSpec spec;
  spec.start = leg.start;
  spec.wafer = wafer;
  for (const TravelSegment seg : kAllTravelSegments) {
    const Placed& p = s[std::size_t(seg)];
    if (p.profile)
      spec.axes[axis_of(seg)].push_back({p.to, p.start_time, *p.profile, limits[std::size_t(seg)]});
  }
  return spec;
}

// When θ has turned far enough to be at a passed station's angle.
double turn_time_at(const Placed& turn, const Station& s) {
  const double lo = std::min(turn.from, turn.to);
  const double at = s.theta + 2.0 * std::numbers::pi * std::ceil((lo - s.theta) / (2.0 * std::numbers::pi));
  const double travelled = turn.to > turn.from ? at - turn.from : turn.from - at;
  return turn.time_to_cover(travelled);
}

}  // namespace

Axis axis_of(TravelSegment s) {
  switch (s) {
    case TravelSegment::kRetract:
    case TravelSegment::kExtend:
      return Axis::kR;
    case TravelSegment::kTurn:
      return Axis::kTheta;
    case TravelSegment::kHeight:
      return Axis::kZ;
  }
  return Axis::kR;
}

TransferShape slowed(const TransferShape& shape, double k) {
  TransferShape out = shape;
  for (MotionLimits& l : out.limits) l = time_scaled_limits(l, k);
  return out;
}

PathSpec overlapped_travel(const TransferLeg& leg, const SlipCondition& wafer, const TransferShape& shape) {
  std::array<Placed, kTravelSegments> s = segments_of(leg, shape);
  Placed& retract = s[std::size_t(TravelSegment::kRetract)];
  Placed& turn = s[std::size_t(TravelSegment::kTurn)];
  Placed& height = s[std::size_t(TravelSegment::kHeight)];
  Placed& extend = s[std::size_t(TravelSegment::kExtend)];
  // r is within a clearance c while retracting from this time on, and while extending until this
  // time after the extension starts.
  const auto inside_from = [&](double c) { return retract.time_to_cover(leg.start[Axis::kR] - c); };
  const auto inside_until = [&](double c) { return extend.time_to_cover(c - shape.retract_radius); };
  const double clear = inside_from(leg.from.clearance);
  double turn_earliest = clear;
  for (const Station& c : leg.passed)
    turn_earliest = std::max(turn_earliest, inside_from(c.clearance) - turn_time_at(turn, c));
  const double retracted = retract.end_time();
  turn.start_time = turn_earliest + shape.turn_delay * std::max(0.0, retracted - turn_earliest);
  height.start_time = clear + shape.height_delay * std::max(0.0, retracted - clear);
  // θ and z are done by the time r passes to.clearance; θ passes each station within its clearance.
  double extend_start = retracted;
  if (extend.profile) {
    const double through = inside_until(leg.to.clearance);
    extend_start = std::max({extend_start, turn.end_time() - through, height.end_time() - through});
    for (const Station& c : leg.passed)
      extend_start =
          std::max(extend_start, turn.start_time + turn_time_at(turn, c) - inside_until(c.clearance));
  } else {
    extend_start = std::max({extend_start, turn.end_time(), height.end_time()});
  }
  extend.start_time = extend_start;
  return path_of(leg, wafer, s, shape.limits);
}

PathSpec sequential_travel(const TransferLeg& leg, const SlipCondition& wafer, const TransferShape& shape) {
  std::array<Placed, kTravelSegments> s = segments_of(leg, shape);
  double t = 0.0;
  for (Placed& p : s) {
    p.start_time = t;
    t = p.end_time();
  }
  return path_of(leg, wafer, s, shape.limits);
}

PathSpec sequential_segment(const TransferLeg& leg, const SlipCondition& wafer, const TransferShape& shape,
                            TravelSegment segment) {
  const std::array<Placed, kTravelSegments> s = segments_of(leg, shape);
  PathSpec out;
  out.start = leg.start;
  out.wafer = wafer;
  for (const TravelSegment before : kAllTravelSegments) {
    if (before == segment) break;
    out.start[axis_of(before)] = s[std::size_t(before)].to;
  }
  const Placed& p = s[std::size_t(segment)];
  if (p.profile)
    out.axes[axis_of(segment)].push_back({p.to, 0.0, *p.profile, shape.limits[std::size_t(segment)]});
  return out;
}

namespace {

// The exchange's segments: A's retract to home, the turn, the height change, B's extension from home.
std::array<Placed, kTravelSegments> exchange_segments(const TransferLeg& leg, const TransferShape& shape,
                                                      double home_radius) {
  TransferShape to_home = shape;
  to_home.retract_radius = home_radius;
  return segments_of(leg, to_home);
}

// Each blade's path: A's r from the station, B's r from home, θ and z shared.
BladePaths exchange_paths(const TransferLeg& leg, const SlipCondition& wafer,
                          const std::array<Placed, kTravelSegments>& s, const TransferShape& shape,
                          double home_radius) {
  const PathSpec both = path_of(leg, wafer, s, shape.limits);
  BladePaths out{both, both};
  const Placed& retract = s[std::size_t(TravelSegment::kRetract)];
  const Placed& extend = s[std::size_t(TravelSegment::kExtend)];
  out.a.axes[Axis::kR].clear();
  out.b.axes[Axis::kR].clear();
  out.b.start[Axis::kR] = home_radius;
  if (retract.profile)
    out.a.axes[Axis::kR].push_back({retract.to, retract.start_time, *retract.profile,
                                    shape.limits[std::size_t(TravelSegment::kRetract)]});
  if (extend.profile)
    out.b.axes[Axis::kR].push_back(
        {extend.to, extend.start_time, *extend.profile, shape.limits[std::size_t(TravelSegment::kExtend)]});
  return out;
}

}  // namespace

BladePaths exchange_travel(const TransferLeg& leg, const SlipCondition& wafer, const TransferShape& shape,
                           double home_radius) {
  std::array<Placed, kTravelSegments> s = exchange_segments(leg, shape, home_radius);
  Placed& retract = s[std::size_t(TravelSegment::kRetract)];
  Placed& turn = s[std::size_t(TravelSegment::kTurn)];
  Placed& height = s[std::size_t(TravelSegment::kHeight)];
  Placed& extend = s[std::size_t(TravelSegment::kExtend)];
  const double r = leg.start[Axis::kR];
  // A is within the deepest clearance (θ may turn, z move) from this time on, within the station's
  // own (B may pass it) from that one.
  const double clear = retract.time_to_cover(r - leg.deepest_clearance);
  const double out_of_station = retract.time_to_cover(r - leg.from.clearance);
  const double retracted = retract.end_time();
  turn.start_time = clear + shape.turn_delay * std::max(0.0, retracted - clear);
  height.start_time = clear + shape.height_delay * std::max(0.0, retracted - clear);
  // B reaches the station's clearance, and the deepest, this long after it starts.
  const double to_station = extend.time_to_cover(leg.to.clearance - home_radius);
  const double to_deepest = extend.time_to_cover(leg.deepest_clearance - home_radius);
  extend.start_time = std::max(
      {0.0, out_of_station - to_station, height.end_time() - to_station, turn.end_time() - to_deepest});
  return exchange_paths(leg, wafer, s, shape, home_radius);
}

BladePaths sequential_exchange(const TransferLeg& leg, const SlipCondition& wafer, const TransferShape& shape,
                               double home_radius) {
  std::array<Placed, kTravelSegments> s = exchange_segments(leg, shape, home_radius);
  double t = 0.0;
  for (Placed& p : s) {
    p.start_time = t;
    t = p.end_time();
  }
  return exchange_paths(leg, wafer, s, shape, home_radius);
}

double travel_end(const PathSpec& travel) {
  double end = 0.0;
  for (const Axis a : kAllAxes) {
    for (const PathSegmentSpec& s : travel.axes[a]) end = std::max(end, s.start_time + s.profile.duration());
  }
  return end;
}

PathSpec with_stroke(PathSpec travel, const TransferLeg& leg, double stroke_start,
                     const MotionLimits& limits) {
  if (!leg.has_stroke()) return travel;
  const Profile p =
      limit_driven_profile(ProfileKind::kTimeOptimal, std::abs(leg.z_final - leg.z_clear), limits);
  travel.axes[Axis::kZ].push_back({leg.z_final, stroke_start, p, limits});
  return travel;
}

}  // namespace takt
