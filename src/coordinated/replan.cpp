// A new move from a motion's exact state mid-move (docs/method.md §28).
#include "takt/coordinated/replan.hpp"

#include <algorithm>
#include <array>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "state_sync.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

// Below this factor no slower run is tried (each halving runs the motion's ramps 8 times longer).
constexpr double kLeastFactor = 1.0 / 256.0;
constexpr std::uintmax_t kMaxFactorIterations = 40;
// The first factor tried sits this far below the one a margin rising as 1/f² would give.
constexpr double kFirstGuessShare = 0.8;
// The drive's limits at factor f: velocity ·f, acceleration ·f²; the jerk is kept, so that the
// drive may always change its acceleration at full rate (lowered too, it would hold a start's
// acceleration longer and carry its velocity past where the wafer slips).
MotionLimits lowered_limits(const MotionLimits& m, double f) {
  return {m.velocity * f, m.acceleration * f * f, m.deceleration * f * f, m.jerk, m.decel_jerk};
}

// The move at limit factor f.
Move move_at(const detail::AxisStates& s, const DriveLimits& drive, Sync sync, const SlipCondition& wafer,
             double f) {
  DriveLimits kept;
  PolarPoint start, target;
  for (const Axis a : kAllAxes) {
    start[a] = s.start[a].position;
    target[a] = s.target[a].position;
    if (s.moves[a]) kept[a] = lowered_limits(*drive[a], f);
  }
  return Move(start, target, sync, wafer, detail::synchronized_motions(s, kept, sync, std::nullopt, {}),
              kept);
}

// The instant within the motion, and the target checked as a move's ends are (the motion's own
// start is valid already).
template <class Motion>
void require_request(const Motion& motion, double t, const PolarPoint& target) {
  if (!(t >= 0.0 && t <= motion.duration()))
    throw InputError("t must lie within the motion, [0, " + format_number(motion.duration()) + "] s (got " +
                     format_number(t) + ")");
  validate_ends(MoveSpec{motion.start(), target, Sync::kNone, motion.wafer(), {}});
}

// How far the move is from slipping, continuous in it: ≥ 0 exactly when slip_safe() holds.
double slip_slack(const Move& m) {
  const SlipCondition& w = m.wafer();
  const double margin = least_margin(m) / w.safety_factor - 1.0;
  const double lift = 1.0 + lowest_z_acceleration(m) * w.safety_factor / w.gravity;
  return std::min(margin, lift);
}

// A move at a lowered factor, or none when its motions cannot be held in double precision (so slow
// that a duration passes takt's range).
template <class Build>
std::optional<Move> built_or_none(const Build& build, double f) {
  try {
    return build(f);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

Replan replan_from(const MoveState& state, const PolarPoint& target, const DriveLimits& drive, Sync sync,
                   const SlipCondition& wafer) {
  PerAxis<State> rest;
  for (const Axis a : kAllAxes) rest[a] = {target[a], 0.0, 0.0, 0.0};
  const detail::AxisStates s = detail::axis_states(state.axes, rest);
  for (const Axis a : kAllAxes) {
    if (s.moves[a] && !drive[a])
      throw InputError("limits: " + axis_field(a) + " moves and has no drive limits to replan it under");
  }
  // The state at t is the new move's first instant whatever its limits: it must keep the wafer.
  const double first = slip_margin(wafer.friction_coefficient, wafer.gravity,
                                   state.axes[Axis::kZ].acceleration, state.wafer.magnitude());
  if (first < wafer.safety_factor)
    throw InputError("wafer.safety_factor: the state at t has a slip margin of " + format_number(first) +
                     " < " + format_number(wafer.safety_factor) +
                     " already; no replan from it keeps the wafer");
  const auto build = [&](double f) { return move_at(s, drive, sync, wafer, f); };
  Move full = build(1.0);
  if (slip_slack(full) >= 0.0) return {std::move(full), 1.0};
  // The largest factor that keeps the wafer: from the factor that would keep it if the margin rose
  // as 1/f² (as it does for a motion from rest), lowered until one does, then the slack's root
  // between that and the last that did not.
  const double slack_full = slip_slack(full);
  double hi = 1.0, slack_hi = slack_full, slack_lo = 0.0;
  double lo = std::clamp(std::sqrt(std::max(0.0, 1.0 + slack_full)) * kFirstGuessShare, kLeastFactor,
                         kFirstGuessShare);
  std::optional<Move> kept;
  for (; lo >= kLeastFactor; hi = lo, lo /= 2.0) {
    std::optional<Move> m = built_or_none(build, lo);
    if (!m) break;
    slack_lo = slip_slack(*m);
    if (slack_lo >= 0.0) {
      kept.emplace(std::move(*m));
      break;
    }
    slack_hi = slack_lo;
  }
  if (!kept)
    throw InputError("wafer.safety_factor: no common lowering of the axes' limits (down to 1/" +
                     format_number(1.0 / kLeastFactor) +
                     ") keeps the wafer's slip margin at its safety factor from this state");
  if (slack_lo == 0.0) return {std::move(*kept), lo};
  // In u = 1/f² the accelerations, and so the margin, change about linearly: few steps find it. The
  // bracket's safe end is the least u seen that keeps the wafer: its move is kept as it is found.
  double kept_u = 1.0 / (lo * lo);
  const auto slack = [&](double u) {
    Move m = build(1.0 / std::sqrt(u));
    const double value = slip_slack(m);
    if (value >= 0.0 && u < kept_u) {
      kept_u = u;
      kept.emplace(std::move(m));
    }
    return value;
  };
  std::uintmax_t iterations = kMaxFactorIterations;
  const auto [u_unsafe, u_safe] = boost::math::tools::toms748_solve(
      slack, 1.0 / (hi * hi), kept_u, slack_hi, slack_lo,
      [](double a, double b) { return std::abs(b - a) <= 2.0 * kReplanFactorShare * std::min(a, b); },
      iterations);
  (void)u_unsafe;
  (void)u_safe;
  return {std::move(*kept), 1.0 / std::sqrt(kept_u)};
}

}  // namespace

Replan replan(const Move& move, double t, const PolarPoint& target, const DriveLimits& limits) {
  require_request(move, t, target);
  return replan_from(move.at(t), target, limits, move.sync(), move.wafer());
}

Replan replan(const Path& path, double t, const PolarPoint& target, const DriveLimits& limits, Sync sync) {
  require_request(path, t, target);
  return replan_from(path.at(t), target, limits, sync, path.wafer());
}

Move Move::replan(double t, const PolarPoint& target) const {
  return takt::replan(*this, t, target, limits_).move;
}

Move Path::replan(double t, const PolarPoint& target, Sync sync) const {
  return takt::replan(*this, t, target, limits_at(t), sync).move;
}

}  // namespace takt
