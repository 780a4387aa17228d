#include "leg_designs.hpp"

#include <cmath>
#include <numbers>
#include <numeric>
#include <set>

#include "takt/design/move_scaling.hpp"
#include "takt/error.hpp"
#include "transfer_schedule.hpp"

namespace takt {
namespace {

constexpr std::string_view kRouteField = "--route";
// Legs whose start angles differ by less than this are the same leg (sums of turns round) [rad].
constexpr double kSameAngle = 1e-9;

}  // namespace

RouteSteps route_steps(const Cell& cell, const std::vector<std::string>& route) {
  if (route.size() < 2)
    throw InputError("--route must name at least two steps (got " + std::to_string(route.size()) + ")");
  RouteSteps out;
  out.stations = &cell.stations;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < route.size(); ++i) {
    out.chambers.push_back(cell.step(route[i], kRouteField));
    out.names.push_back(route[i]);
    if (i > 0 && route[i] == route[i - 1])
      throw InputError("--route: step '" + route[i] + "' twice in a row");
    const bool closes = i + 1 == route.size() && route[i] == route.front();
    if (!seen.insert(route[i]).second && !closes)
      throw InputError("--route: step '" + route[i] +
                       "' is visited twice (only the first may close the route)");
    out.closes = closes;
  }
  return out;
}

// The rounds after which every step's chambers have taken their turns: one wafer a round.
int rounds_of(const RouteSteps& route) {
  int rounds = 1;
  for (const auto& chambers : route.chambers) rounds = std::lcm(rounds, int(chambers.size()));
  return rounds;
}

namespace {

// An empty leg from a station to itself: the blade, lowered after placing, lifts under the next wafer.
CycleLeg lift_in_place(const Cell& cell, const Station& s, double theta) {
  CycleLeg out;
  out.kind = "empty";
  out.leg.from = out.leg.to = s;
  out.leg.loaded = false;
  out.leg.start = {{s.radius, theta, s.z}};
  out.leg.theta_target = theta;
  out.leg.z_clear = s.z;
  out.leg.z_final = s.z + s.stroke;
  out.leg.deepest_clearance = s.clearance;
  TransferRun run;
  run.path.start = out.leg.start;
  run.path.wafer = cell.wafer;
  if (s.stroke > 0.0) {
    run.path =
        with_stroke(run.path, out.leg, 0.0, vertical_slip_limits(cell.limits[Axis::kZ], cell.wafer, true));
    run.stroke_time = run.transfer_time = Path(run.path).duration();
  }
  run.keep_out.min_radius = s.radius;
  run.motors = check_motors(Path(run.path), cell);
  out.designed = out.sequential = run;
  return out;
}

CycleLeg design_leg(const Cell& cell, const Station& from, const Station& to, bool loaded,
                    std::optional<double> theta, const OptimizerOptions& o, long long& evaluations) {
  if (from.name == to.name) return lift_in_place(cell, from, theta.value_or(from.theta));
  const TransferLeg leg = plan_leg(cell, from, to, loaded, theta, kRouteField);
  const TransferDesign d = design_transfer(cell, leg, o);
  evaluations += d.evaluations;
  return {loaded ? "loaded" : "empty", "A", leg, d.designed, d.sequential, 0.0, d.scaled_polar,
          d.path_lower_bound};
}

// A path turned by `delta` in θ.
void turn_path(PathSpec& path, double delta) {
  path.start[Axis::kTheta] += delta;
  for (PathSegmentSpec& s : path.axes[Axis::kTheta]) s.target += delta;
}

void turn_paths(BladePaths& paths, double delta) {
  turn_path(paths.a, delta);
  turn_path(paths.b, delta);
}

}  // namespace

CycleLeg turned_leg(CycleLeg leg, double delta) {
  if (delta == 0.0) return leg;
  leg.leg.start[Axis::kTheta] += delta;
  leg.leg.theta_target += delta;
  turn_path(leg.designed.path, delta);
  turn_path(leg.sequential.path, delta);
  if (leg.scaled_polar) turn_path(leg.scaled_polar->run.path, delta);
  if (leg.blades) turn_paths(*leg.blades, delta);
  if (leg.swap) {
    turn_paths(leg.swap->designed.path, delta);
    turn_paths(leg.swap->sequential.path, delta);
    leg.swap->leg.theta_a += delta;
    leg.swap->leg.theta_b += delta;
  }
  return leg;
}

CycleLeg LegDesigns::leg(const PlannedLeg& p, std::optional<double> theta) {
  const TransferLeg plan = p.from == p.to ? lift_in_place(cell_, *p.from, theta.value_or(p.from->theta)).leg
                                          : plan_leg(cell_, *p.from, *p.to, p.loaded, theta, kRouteField);
  for (const CycleLeg& d : designed_) {
    if (same_leg(d.leg, plan)) return turned_leg(d, plan.start[Axis::kTheta] - d.leg.start[Axis::kTheta]);
  }
  if (progress_) progress_(std::string(p.loaded ? "loaded " : "empty ") + p.from->name + " → " + p.to->name);
  designed_.push_back(design_leg(cell_, *p.from, *p.to, p.loaded, theta, optimizer_, evaluations_));
  return designed_.back();
}

bool LegDesigns::same_leg(const TransferLeg& a, const TransferLeg& b) {
  const double turn_a = a.theta_target - a.start[Axis::kTheta];
  const double turn_b = b.theta_target - b.start[Axis::kTheta];
  return a.from.name == b.from.name && a.to.name == b.to.name && a.loaded == b.loaded &&
         std::abs(turn_a - turn_b) < kSameAngle &&
         std::abs(std::remainder(a.start[Axis::kTheta] - b.start[Axis::kTheta], 2.0 * std::numbers::pi)) <
             kSameAngle;
}

std::vector<CycleLeg> legs_in_order(const std::vector<PlannedLeg>& planned, LegDesigns& designs) {
  return back_to_back(planned, [&](std::size_t i, const CycleLeg* before) {
    return designs.leg(planned[i], theta_after(before));
  });
}

}  // namespace takt
