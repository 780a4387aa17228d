#include "takt/cell/carry_design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/design/move_scaling.hpp"
#include "takt/error.hpp"
#include "takt/math/bisection.hpp"
#include "takt/profile/synchronization.hpp"
#include "transfer_parts.hpp"

namespace takt {
namespace {

// Positions within this of a rule's value keep it (the path's rounding) [mm, rad].
constexpr double kCarryTolerance = 1e-9;
// Halvings that find where the empty blade comes within a clearance (to well under a microsecond).
constexpr int kClearHalvings = 64;

// The empty blade's r: home at its drive limits (no wafer rides on it), from t = 0.
std::vector<PathSegmentSpec> empty_retraction(const Cell& cell, const CarryLeg& leg) {
  if (leg.empty_radius <= cell.home_radius + kCarryTolerance) return {};
  const MotionLimits& drive = cell.limits[Axis::kR];
  return {{cell.home_radius, 0.0,
           limit_driven_profile(ProfileKind::kTimeOptimal, leg.empty_radius - cell.home_radius, drive),
           drive}};
}

bool turns(const CarryLeg& leg) {
  return std::abs(leg.target[Axis::kTheta] - leg.start[Axis::kTheta]) > kCarryTolerance;
}

// The least clearance of the stations a blade's direction passes while θ turns, its ends included.
double swept_clearance(const Cell& cell, const CarryLeg& leg, const Blade& blade) {
  double least = std::numeric_limits<double>::infinity();
  for (const Station& s : cell.stations) {
    if (angle_sweeps(leg.start[Axis::kTheta] + blade.angle, leg.target[Axis::kTheta] + blade.angle, s.theta))
      least = std::min(least, s.clearance);
  }
  return least;
}

// When the empty blade first comes within `radius` (at once when it starts there).
double within_at(const PathSpec& empty, double radius) {
  const Path path(empty);
  const auto outside = [&](double t) {
    return path.axis_at(Axis::kR, t).position > radius + kCarryTolerance;
  };
  if (!outside(0.0)) return 0.0;
  if (outside(path.duration())) return path.duration();
  return bisect({0.0, path.duration()}, outside, kClearHalvings, 0.0).hi;
}

// θ and z as the carry runs them, from t = 0 with r at home radius: together (`concurrent`) or z after
// θ. Each starts at its drive limits, z's downward acceleration within lift-off; θ alone, and then the
// two together, run as much slower as the wafer needs (one factor each: docs/method.md §23). An empty
// move runs at the drive limits.
PathSpec turn_and_height(const Cell& cell, const CarryLeg& leg, bool concurrent) {
  PathSpec move;
  move.start = leg.start;
  move.wafer = cell.wafer;
  const double dz = leg.target[Axis::kZ] - leg.start[Axis::kZ];
  MotionLimits theta = cell.limits[Axis::kTheta];
  MotionLimits z =
      leg.loaded ? vertical_slip_limits(cell.limits[Axis::kZ], cell.wafer, dz > 0.0) : cell.limits[Axis::kZ];
  const auto build = [&] {
    move.axes[Axis::kTheta].clear();
    move.axes[Axis::kZ].clear();
    double z_from = 0.0;
    if (turns(leg)) {
      const Profile p = limit_driven_profile(
          ProfileKind::kTimeOptimal, std::abs(leg.target[Axis::kTheta] - leg.start[Axis::kTheta]), theta);
      move.axes[Axis::kTheta].push_back({leg.target[Axis::kTheta], 0.0, p, theta});
      if (!concurrent) z_from = p.duration();
    }
    if (std::abs(dz) > kCarryTolerance)
      move.axes[Axis::kZ].push_back({leg.target[Axis::kZ], z_from,
                                     limit_driven_profile(ProfileKind::kTimeOptimal, std::abs(dz), z), z});
  };
  build();
  if (!turns(leg) || !leg.loaded) return move;
  PathSpec turn_alone = move;
  turn_alone.axes[Axis::kZ].clear();
  theta = time_scaled_limits(theta, slip_scale(Path(turn_alone), 1.0));
  build();
  if (!concurrent) return move;
  const double k = slip_scale(Path(move), 1.0);
  theta = time_scaled_limits(theta, k);
  z = time_scaled_limits(z, k);
  build();
  return move;
}

void append_move(PathSpec& path, const PathSpec& move, double from) {
  for (const Axis a : {Axis::kTheta, Axis::kZ}) {
    for (PathSegmentSpec seg : move.axes[a]) {
      seg.start_time += from;
      path.axes[a].push_back(std::move(seg));
    }
  }
}

// Each blade's reach where its direction passes a station while θ turns, and r never below home.
KeepOutCheck check_carry_keep_out(const Cell& cell, const BladePaths& paths) {
  const std::array<Path, kBlades> blade{Path(paths.a), Path(paths.b)};
  const double end = std::max(blade[0].duration(), blade[1].duration());
  std::vector<double> times;
  const auto ticks = (long long)std::ceil(end * cell.arm.rate);
  for (long long k = 0; k <= ticks; ++k) times.push_back(std::min(end, double(k) / cell.arm.rate));
  std::sort(times.begin(), times.end());
  KeepOutCheck out;
  out.min_radius = cell.home_radius;
  std::array<double, kBlades> last_r{blade[0].axis_at(Axis::kR, 0.0).position,
                                     blade[1].axis_at(Axis::kR, 0.0).position};
  double last_theta = blade[0].axis_at(Axis::kTheta, 0.0).position;
  for (const double t : times) {
    const double theta = blade[0].axis_at(Axis::kTheta, t).position;
    for (std::size_t i = 0; i < kBlades && out.ok; ++i) {
      const double r = blade[i].axis_at(Axis::kR, t).position;
      out.min_radius = std::min(out.min_radius, r);
      const double reach = std::max(r, last_r[i]);
      if (r < cell.home_radius - kCarryTolerance) {
        out.ok = false;
        out.violation =
            "blade " + cell.blades[i].name + " below robot.home_radius at t = " + format_number(t) + " s";
      }
      for (const Station& s : cell.stations) {
        if (!out.ok || theta == last_theta || reach <= s.clearance + kCarryTolerance) continue;
        if (!angle_sweeps(last_theta + cell.blades[i].angle, theta + cell.blades[i].angle, s.theta)) continue;
        out.ok = false;
        out.violation = "blade " + cell.blades[i].name + " passes " + s.name +
                        " beyond its clearance at t = " + format_number(t) + " s";
      }
      last_r[i] = r;
    }
    last_theta = theta;
  }
  return out;
}

// The carry run: the blade out at `from` home from t = 0 (the other holds the wafer, if any, at home
// radius), θ and z from when it is clear (the designed carry, together) or home (the sequential one,
// one after the other); settled and checked.
CarryRun run_carry(const Cell& cell, const CarryLeg& leg, bool sequential, const ArmDynamics& arm) {
  PathSpec home;
  home.start = leg.start;
  home.wafer = cell.wafer;
  PathSpec leaving = home;
  leaving.start[Axis::kR] = leg.empty_radius;
  leaving.axes[Axis::kR] = empty_retraction(cell, leg);
  double move_from = 0.0;
  if (sequential) {
    move_from = Path(leaving).duration();
  } else if (turns(leg)) {
    move_from = within_at(leaving, swept_clearance(cell, leg, cell.blades[leg.retracting]));
  }
  const PathSpec move = turn_and_height(cell, leg, !sequential);
  append_move(home, move, move_from);
  append_move(leaving, move, move_from);
  CarryRun out;
  out.path = leg.retracting == 0 ? BladePaths{leaving, home} : BladePaths{home, leaving};
  out.travel_time = std::max(Path(home).duration(), Path(leaving).duration());
  std::optional<double> settled = 0.0;
  for (const PathSpec* p : {&home, &leaving}) {
    const std::optional<double> s = simulate_arm(Path(*p), arm, out.travel_time).settling_time;
    settled = s && settled ? std::optional(std::max(*settled, *s)) : std::nullopt;
  }
  out.min_slip_margin = std::numeric_limits<double>::infinity();
  if (leg.loaded) {  // the wafer rides on the blade at home radius
    const WaferExtremes e = wafer_extremes(Path(home));
    out.min_slip_margin = e.min_margin;
    out.peak_wafer_acceleration = e.peak_acceleration;
  }
  out.keep_out = check_carry_keep_out(cell, out.path);
  out.settling_time = settled.value_or(std::numeric_limits<double>::quiet_NaN());
  out.carry_time = out.travel_time + out.settling_time;
  if (!settled)
    out.not_settled = "the arm does not settle within " + format_number(cell.arm.settling.window) +
                      " s after the carry to " + leg.to.name;
  return out;
}

bool carry_beats(const CarryRun& a, const CarryRun& b) {
  if (a.not_settled || !a.keep_out.ok) return false;
  return b.not_settled || !b.keep_out.ok || a.carry_time < b.carry_time;
}

}  // namespace

CarryLeg plan_move(const Cell& cell, const Station& from, const Station& to, const MoveEnds& ends,
                   std::string_view field) {
  Station leaving = from;  // θ as the leg before leaves it (named apart: a move may return to `from`)
  leaving.name += " (leaving)";
  leaving.theta = ends.theta_start;
  Station facing_to = to;  // θ with the facing blade facing `to`
  facing_to.theta -= cell.blades[ends.facing].angle;
  const TransferLeg turn = plan_leg(cell, leaving, facing_to, true, ends.theta_start, field);
  CarryLeg out;
  out.from = from;
  out.to = to;
  out.carrier = ends.facing;
  out.loaded = ends.loaded;
  out.retracting = ends.retracting;
  out.empty_radius = ends.retract_from;
  out.start = {cell.home_radius, ends.theta_start, ends.z_start};
  out.target = {cell.home_radius, turn.theta_target, ends.z_target};
  return out;
}

CarryLeg plan_carry(const Cell& cell, const Station& from, const Station& to, std::size_t carrier,
                    double theta_start, std::string_view field) {
  const Blade& y = cell.blades[1 - carrier];
  MoveEnds ends;
  ends.theta_start = theta_start;
  ends.z_start = from.z - y.height;
  ends.retracting = 1 - carrier;
  ends.retract_from = std::min(from.radius, from.clearance);
  ends.facing = carrier;
  ends.z_target = to.z - y.height;
  return plan_move(cell, from, to, ends, field);
}

CarryDesign design_carry(const Cell& cell, const CarryLeg& leg) {
  CarryDesign out;
  out.leg = leg;
  const ArmDynamics arm(cell.arm, cell.arm.rate, FrequencyModel::kPerStep, cell.home_radius,
                        std::max({leg.from.radius, leg.to.radius, cell.home_radius}), cell.kinematics);
  out.designed = run_carry(cell, leg, false, arm);
  out.sequential = run_carry(cell, leg, true, arm);
  if (carry_beats(out.sequential, out.designed)) out.designed = out.sequential;
  if (out.designed.not_settled)
    throw InputError("robot.settling.window: " + *out.designed.not_settled + ", designed or sequential");
  return out;
}

}  // namespace takt
