#include "takt/cell/cycle.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>

#include "cycle_schedule.hpp"
#include "leg_designs.hpp"
#include "takt/design/move_scaling.hpp"
#include "takt/error.hpp"
#include "takt/profile/synchronization.hpp"
#include "transfer_schedule.hpp"

namespace takt {
namespace {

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

}  // namespace

Sequence sequence_of(const Cell& cell, Sequence requested) {
  if (requested == Sequence::kSwap && cell.blades.size() != kBlades)
    throw InputError("--sequence swap needs a robot with two blades ([[robot.blade]], docs/cell-spec.md)");
  if (requested == Sequence::kSwap)
    throw InputError(
        "--sequence swap: the swap sequence of a dual-blade robot's cycle is not built yet "
        "(`takt swap` designs one swap; docs/cell-spec.md, \"Cycle\")");
  return Sequence::kBackward;  // auto: the only sequence built so far
}

CycleResult steady_cycle(const Cell& cell, const RouteSteps& route, LegDesigns& designs) {
  CycleResult out;
  out.route = route.names;
  out.wafers_per_period = rounds_of(route);
  const std::vector<PlannedLeg> planned = backward_period(route, out.wafers_per_period);
  out.legs = legs_in_order(planned, designs);
  double robot = 0.0;
  out.sequential_robot_cycle_time = 0.0;
  for (const CycleLeg& leg : out.legs) {
    robot += leg.designed.transfer_time;
    const std::optional<double> sequential = leg.sequential.settled_time();
    out.sequential_robot_cycle_time = sequential && out.sequential_robot_cycle_time
                                          ? *out.sequential_robot_cycle_time + *sequential
                                          : std::optional<double>();
  }
  out.robot_cycle_time = robot / out.wafers_per_period;
  if (out.sequential_robot_cycle_time) *out.sequential_robot_cycle_time /= out.wafers_per_period;
  schedule_period(route, planned, cell.arm.rate, out);
  out.wafers_per_hour = kSecondsPerHour / out.cycle_time;
  out.trajectory = trajectory_of(cell, out.legs);
  return out;
}

CycleResult design_cycle(const Cell& cell, const std::vector<std::string>& route, const OptimizerOptions& o,
                         const CycleProgress& progress, Sequence sequence) {
  const auto started = std::chrono::steady_clock::now();
  o.validate();
  const Sequence run = sequence_of(cell, sequence);
  const RouteSteps steps = route_steps(cell, route);
  LegDesigns designs(cell, o, progress);
  CycleResult out = steady_cycle(cell, steps, designs);
  out.sequence = run;
  out.evaluations = designs.evaluations();
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace takt
