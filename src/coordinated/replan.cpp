// A new move from a motion's exact state mid-move (docs/method.md §28).
#include "takt/coordinated/replan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "state_sync.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

// Below this factor no slower run is tried (each halving runs the motion's ramps 8 times longer):
// in u = 1/f², at most kMostU.
constexpr double kLeastFactor = 1.0 / 256.0;
constexpr double kMostU = 1.0 / (kLeastFactor * kLeastFactor);
constexpr int kMaxFactorTrials = 60;
// u is found to this share of itself (f to kReplanFactorShare).
constexpr double kUShare = 2.0 * kReplanFactorShare;
// A step towards the slack's root on the line through the last two trials goes this much further,
// so that the first trial past the root is usually the next one.
constexpr double kReachShare = 1.1;
// Narrowing, a trial sits this share of the tolerance past the estimated root, on the side of the
// end not replaced last: where the estimate is good, the next trial closes the bracket.
constexpr double kNudgeShare = 0.45;
// ... and at least this share of the bracket inside either end.
constexpr double kInsideShare = 1e-3;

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

// One factor tried, in u = 1/f², and how far its move is from slipping.
struct Trial {
  double u = 0.0;
  double slack = 0.0;
};

// The largest factor whose move keeps the wafer (docs/method.md §28): in u = 1/f² the accelerations,
// and so the margin, change about linearly (exactly so from rest), so a line through two trials
// points close to the slack's root. First a trial that keeps the wafer is reached along such lines,
// then the bracket is narrowed until it is within the tolerance. (Boost's TOMS 748, used before, closed
// the bracket from one side on this kinked slack: about 17 moves built where this builds 13.) The move
// at the bracket's safe end is kept as it is found, not built again.
template <class Build>
class FactorSearch {
 public:
  FactorSearch(const Build& build, Trial unsafe) : build_(build), unsafe_(unsafe) {}

  // From the full limits (which slip) to the first trial that keeps the wafer.
  void bracket() {
    // From the full limits, the line of a motion from rest: its margin in proportion to u, or when
    // the lift rules (a slack below −1), its z̈ in proportion to 1/u.
    const double kept_share = 1.0 + unsafe_.slack;
    double u = kept_share > 0.0 ? unsafe_.u / kept_share : unsafe_.u * (1.0 - unsafe_.slack);
    // The least step doubles each trial, so that a slack that hardly rises cannot hold the search:
    // from the tolerance it reaches a doubling of u within nine trials.
    for (double least_step = kUShare; !kept_; least_step *= 2.0) {
      u = std::min(std::max(unsafe_.u + kReachShare * (u - unsafe_.u), unsafe_.u * (1.0 + least_step)),
                   kMostU);
      const std::optional<Trial> t = trial(u);
      if (!t) break;
      if (kept_) break;
      const Trial previous = unsafe_;
      unsafe_ = *t;
      if (unsafe_.u >= kMostU) break;
      u = root_on_line(previous, unsafe_).value_or(2.0 * unsafe_.u);
    }
    if (!kept_)
      throw InputError("wafer.safety_factor: no common lowering of the axes' limits (down to 1/" +
                       format_number(1.0 / kLeastFactor) +
                       ") keeps the wafer's slip margin at its safety factor from this state");
  }

  // Regula falsi with the Illinois method's halving of an end kept twice (which closes the bracket
  // from both sides even across a kink in the slack), each trial nudged past the estimate towards
  // that end.
  void narrow() {
    double unsafe_slack = unsafe_.slack, safe_slack = safe_.slack;
    int last_side = 0;  // +1: the safe end was replaced last, −1: the unsafe end
    for (int n = 0; n < kMaxFactorTrials && safe_.u - unsafe_.u > kUShare * unsafe_.u; ++n) {
      if (safe_slack == 0.0) break;
      const double width = safe_.u - unsafe_.u;
      const double estimate = unsafe_.u + width * (-unsafe_slack) / (safe_slack - unsafe_slack);
      const double nudge = kNudgeShare * kUShare * unsafe_.u;
      const double inside = kInsideShare * width;
      const double u = std::clamp(last_side > 0 ? estimate - nudge : estimate + nudge, unsafe_.u + inside,
                                  safe_.u - inside);
      const std::optional<Trial> t = trial(u);
      if (!t) break;
      const int side = t->slack >= 0.0 ? 1 : -1;
      if (side > 0) {
        safe_slack = t->slack;
        if (last_side > 0) unsafe_slack /= 2.0;
      } else {
        unsafe_ = *t;
        unsafe_slack = t->slack;
        if (last_side < 0) safe_slack /= 2.0;
      }
      last_side = side;
    }
  }

  [[nodiscard]] Replan result() { return {std::move(*kept_), 1.0 / std::sqrt(safe_.u)}; }

 private:
  // The move at u and its slack; none when it cannot be held in double precision. A move that keeps
  // the wafer at a lower u than any before is kept.
  std::optional<Trial> trial(double u) {
    std::optional<Move> m = built_or_none(build_, 1.0 / std::sqrt(u));
    if (!m) return std::nullopt;
    const Trial t{u, slip_slack(*m)};
    if (t.slack >= 0.0 && (!kept_ || u < safe_.u)) {
      safe_ = t;
      kept_.emplace(std::move(*m));
    }
    return t;
  }

  // Where the line through two trials crosses zero slack, if it rises.
  static std::optional<double> root_on_line(const Trial& a, const Trial& b) {
    const double rise = b.slack - a.slack;
    if (!(rise > 0.0) || !(b.u > a.u)) return std::nullopt;
    return b.u - b.slack * (b.u - a.u) / rise;
  }

  const Build& build_;
  Trial unsafe_;
  Trial safe_;
  std::optional<Move> kept_;
};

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
  const double slack_full = slip_slack(full);
  if (slack_full >= 0.0) return {std::move(full), 1.0};
  FactorSearch search(build, {1.0, slack_full});
  search.bracket();
  search.narrow();
  return search.result();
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
