#include "takt/cell/cycle.hpp"

#include <array>
#include <chrono>
#include <string>
#include <variant>

#include "cycle_schedule.hpp"
#include "leg_designs.hpp"
#include "swap_legs.hpp"
#include "takt/error.hpp"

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
  const bool dual = cell.blades.size() == kBlades;
  if (requested == Sequence::kSwap && !dual)
    throw InputError("--sequence swap needs a robot with two blades ([[robot.blade]], docs/cell-spec.md)");
  return requested == Sequence::kAuto && !dual ? Sequence::kBackward : requested;
}

namespace {

// The figures every sequence's period shares once its legs are designed: the robot's own time, the
// schedule, the trajectory.
void finish_period(const Cell& cell, const RouteSteps& route, const std::vector<PlannedLeg>& planned,
                   CycleResult& out) {
  out.route = route.names;
  out.blades = cell.blades.empty() ? 1 : int(cell.blades.size());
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
}

// Each blade's path through the swap sequence's legs back to back, and when it carries a wafer.
void blade_trajectory(const Cell& cell, CycleResult& out) {
  BladePaths paths{out.legs.front().blades->a, out.legs.front().blades->b};
  for (PathSpec* p : {&paths.a, &paths.b}) {
    p->wafer = cell.wafer;
    for (const Axis a : kAllAxes) p->axes[a].clear();
  }
  for (const CycleLeg& leg : out.legs) {
    for (std::size_t i = 0; i < kBlades; ++i) {
      const PathSpec& from = i == 0 ? leg.blades->a : leg.blades->b;
      PathSpec& to = i == 0 ? paths.a : paths.b;
      for (const Axis a : kAllAxes) {
        for (PathSegmentSpec s : from.axes[a]) {
          s.start_time += leg.start_time;
          to.axes[a].push_back(std::move(s));
        }
      }
      for (const auto& [first, last] : leg.carried[i])
        out.carried[i].emplace_back(first + leg.start_time, last + leg.start_time);
    }
  }
  out.blade_trajectory = std::move(paths);
}

}  // namespace

CycleResult steady_cycle(const Cell& cell, const RouteSteps& route, LegDesigns& designs) {
  CycleResult out;
  out.wafers_per_period = rounds_of(route);
  const std::vector<PlannedLeg> planned = backward_period(route, out.wafers_per_period);
  out.legs = legs_in_order(planned, designs);
  finish_period(cell, route, planned, out);
  return out;
}

CycleResult steady_swap_cycle(const Cell& cell, const RouteSteps& route, SwapLegDesigns& designs) {
  if (!route.closes)
    throw InputError(
        "--route: the swap sequence serves a route that closes (its last step its first, the "
        "FOUP its wafers return to; docs/cell-spec.md, \"Cycle\")");
  CycleResult out;
  out.sequence = Sequence::kSwap;
  out.wafers_per_period = swap_rounds(route);
  const std::vector<PlannedLeg> planned = swap_period(route, out.wafers_per_period);
  out.legs = swap_legs_in_order(planned, designs);
  finish_period(cell, route, planned, out);
  blade_trajectory(cell, out);
  return out;
}

namespace {

// `auto`: both sequences, the faster that keeps every residency limit.
CycleResult faster_sequence(const Cell& cell, const RouteSteps& steps, const OptimizerOptions& o,
                            const CycleProgress& progress) {
  LegDesigns transfers(cell, o, progress);
  SwapLegDesigns swaps(cell, o, progress);
  std::array<std::variant<CycleResult, std::string>, 2> found{
      weighed<CycleResult>([&] { return steady_cycle(cell, steps, transfers); }),
      weighed<CycleResult>([&] { return steady_swap_cycle(cell, steps, swaps); })};
  std::vector<SequenceOption> options;
  CycleResult out = least_of(
      found, [](const CycleResult& c) { return c.cycle_time; },
      [](const CycleResult& c, SequenceOption& option) { option.cycle_time = c.cycle_time; }, options);
  out.options = std::move(options);
  out.evaluations = transfers.evaluations() + swaps.evaluations();
  return out;
}

}  // namespace

CycleResult design_cycle(const Cell& cell, const std::vector<std::string>& route, const OptimizerOptions& o,
                         const CycleProgress& progress, Sequence sequence) {
  const auto started = std::chrono::steady_clock::now();
  o.validate();
  const Sequence run = sequence_of(cell, sequence);
  const RouteSteps steps = route_steps(cell, route);
  CycleResult out;
  if (run == Sequence::kAuto) {
    out = faster_sequence(cell, steps, o, progress);
  } else if (run == Sequence::kSwap) {
    SwapLegDesigns designs(cell, o, progress);
    out = steady_swap_cycle(cell, steps, designs);
    out.evaluations = designs.evaluations();
  } else {
    LegDesigns designs(cell, o, progress);
    out = steady_cycle(cell, steps, designs);
    out.evaluations = designs.evaluations();
  }
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace takt
