#include "takt/cell/cycle.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "takt/design/move_scaling.hpp"
#include "takt/error.hpp"
#include "takt/profile/synchronization.hpp"
#include "transfer_schedule.hpp"

namespace takt {
namespace {

constexpr std::string_view kRouteField = "--route";

std::vector<const Station*> route_stations(const Cell& cell, const std::vector<std::string>& route) {
  if (route.size() < 2)
    throw InputError("--route must name at least two stations (got " + std::to_string(route.size()) + ")");
  std::vector<const Station*> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < route.size(); ++i) {
    out.push_back(&cell.station(route[i], kRouteField));
    if (i > 0 && route[i] == route[i - 1])
      throw InputError("--route: station '" + route[i] + "' twice in a row");
    const bool closes = i + 1 == route.size() && route[i] == route.front();
    if (!seen.insert(route[i]).second && !closes)
      throw InputError("--route: station '" + route[i] +
                       "' is visited twice (only the first may close the route)");
  }
  return out;
}

// An empty leg from a station to itself: the blade, lowered after placing, lifts under the next wafer.
CycleLeg lift_in_place(const Cell& cell, const Station& s, double theta) {
  CycleLeg out;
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
  return {leg, d.designed, d.sequential, 0.0, d.scaled_polar, d.path_lower_bound};
}

// The legs in the pull schedule's order: L_{k−1}, E_{k−1}, …, L_0, E_0, with L_i = S_i → S_{i+1} and
// E_i the empty leg from S_{i+1} to the next pick, S_{i−1} (S_{k−1} after L_0).
std::vector<CycleLeg> cycle_legs(const Cell& cell, const std::vector<const Station*>& s,
                                 const OptimizerOptions& o, const CycleProgress& progress,
                                 long long& evaluations) {
  const std::size_t k = s.size() - 1;
  std::vector<CycleLeg> legs;
  std::optional<double> theta;
  double t = 0.0;
  for (std::size_t n = 0; n < k; ++n) {
    const std::size_t i = k - 1 - n;
    const std::size_t next_pick = (i + k - 1) % k;
    for (const auto& [from, to, loaded] :
         {std::tuple{s[i], s[i + 1], true}, {s[i + 1], s[next_pick], false}}) {
      if (progress) progress(std::string(loaded ? "loaded " : "empty ") + from->name + " → " + to->name);
      CycleLeg leg = design_leg(cell, *from, *to, loaded, theta, o, evaluations);
      leg.start_time = t;
      t += leg.designed.transfer_time;
      theta = leg.leg.theta_target;
      legs.push_back(std::move(leg));
    }
  }
  return legs;
}

// One robot cycle as one path: each leg's segments from its start time on.
PathSpec trajectory_of(const Cell& cell, const std::vector<CycleLeg>& legs) {
  PathSpec out;
  out.start = legs.front().designed.path.start;
  out.wafer = cell.wafer;
  for (const CycleLeg& leg : legs) {
    for (const Axis a : kAllAxes) {
      for (PathSegmentSpec s : leg.designed.path.axes[a]) {
        s.start_time += leg.start_time;
        out.axes[a].push_back(std::move(s));
      }
    }
  }
  return out;
}

// Station S_i (i < k) stands empty from L_i's pick through E_i until L_{i−1} places the next wafer.
void exchanges(const std::vector<const Station*>& s, const std::vector<CycleLeg>& legs, CycleResult& out) {
  const std::size_t k = s.size() - 1;
  const auto loaded = [&](std::size_t i) { return legs[2 * (k - 1 - i)].designed.transfer_time; };
  const auto empty = [&](std::size_t i) { return legs[2 * (k - 1 - i) + 1].designed.transfer_time; };
  double worst = 0.0;
  out.bottleneck = "robot";
  for (std::size_t i = 0; i < k; ++i) {
    const double e = loaded(i) + empty(i) + loaded((i + k - 1) % k);
    out.exchange.push_back({s[i]->name, e, s[i]->process_time});
    const double need = s[i]->process_time + e;
    if (need > out.robot_cycle_time && need > worst) {
      worst = need;
      out.bottleneck = s[i]->name;
    }
  }
  out.cycle_time = std::max(out.robot_cycle_time, worst);
  out.wafers_per_hour = kSecondsPerHour / out.cycle_time;
}

}  // namespace

CycleResult design_cycle(const Cell& cell, const std::vector<std::string>& route, const OptimizerOptions& o,
                         const CycleProgress& progress) {
  const auto started = std::chrono::steady_clock::now();
  o.validate();
  const std::vector<const Station*> stations = route_stations(cell, route);
  CycleResult out;
  out.route = route;
  out.legs = cycle_legs(cell, stations, o, progress, out.evaluations);
  out.sequential_robot_cycle_time = 0.0;
  for (const CycleLeg& leg : out.legs) {
    out.robot_cycle_time += leg.designed.transfer_time;
    const std::optional<double> sequential = leg.sequential.settled_time();
    out.sequential_robot_cycle_time = sequential && out.sequential_robot_cycle_time
                                          ? *out.sequential_robot_cycle_time + *sequential
                                          : std::optional<double>();
  }
  exchanges(stations, out.legs, out);
  out.trajectory = trajectory_of(cell, out.legs);
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace takt
