#include "takt/cell/lot.hpp"

#include <array>
#include <chrono>
#include <optional>
#include <string>
#include <variant>

#include "cycle_schedule.hpp"
#include "leg_designs.hpp"
#include "swap_legs.hpp"
#include "takt/error.hpp"

namespace takt {

namespace {

// One sequence's lot: its steady cycle first (the lot's start-up and drain add only the legs they
// alone run), then the lot on the same designs.
template <class Designs>
LotResult lot_of(const Cell& cell, const RouteSteps& steps, int wafers, Designs& designs,
                 CycleResult (*steady)(const Cell&, const RouteSteps&, Designs&),
                 std::vector<PlannedLeg> (*plan)(const RouteSteps&, int),
                 std::vector<CycleLeg> (*in_order)(const std::vector<PlannedLeg>&, Designs&)) {
  LotResult out;
  out.route = steps.names;
  out.blades = cell.blades.empty() ? 1 : int(cell.blades.size());
  out.lot_size = wafers;
  out.steady = steady(cell, steps, designs);
  out.sequence = out.steady.sequence;
  const std::vector<PlannedLeg> planned = plan(steps, wafers);
  out.legs = in_order(planned, designs);
  schedule_lot(steps, planned, cell.arm.rate, out);
  out.wafers_per_hour = kSecondsPerHour * wafers / out.makespan;
  out.evaluations = designs.evaluations();
  return out;
}

LotResult backward_lot_of(const Cell& cell, const RouteSteps& steps, int wafers, const OptimizerOptions& o,
                          const CycleProgress& progress) {
  LegDesigns designs(cell, o, progress);
  return lot_of(cell, steps, wafers, designs, steady_cycle, backward_lot, legs_in_order);
}

LotResult swap_lot_of(const Cell& cell, const RouteSteps& steps, int wafers, const OptimizerOptions& o,
                      const CycleProgress& progress) {
  SwapLegDesigns designs(cell, o, progress);
  return lot_of(cell, steps, wafers, designs, steady_swap_cycle, swap_lot, swap_legs_in_order);
}

// `auto`: both sequences' lots, the shorter that keeps every residency limit.
LotResult shorter_lot(const Cell& cell, const RouteSteps& steps, int wafers, const OptimizerOptions& o,
                      const CycleProgress& progress) {
  std::array<std::variant<LotResult, std::string>, 2> found{
      weighed<LotResult>([&] { return backward_lot_of(cell, steps, wafers, o, progress); }),
      weighed<LotResult>([&] { return swap_lot_of(cell, steps, wafers, o, progress); })};
  long long evaluations = 0;
  for (const auto& f : found) {
    if (const auto* l = std::get_if<LotResult>(&f)) evaluations += l->evaluations;
  }
  std::vector<SequenceOption> options;
  LotResult out = least_of(
      found, [](const LotResult& l) { return l.makespan; },
      [](const LotResult& l, SequenceOption& option) {
        option.cycle_time = l.steady.cycle_time;
        option.makespan = l.makespan;
      },
      options);
  out.evaluations = evaluations;
  out.steady.options = std::move(options);
  return out;
}

}  // namespace

LotResult run_lot(const Cell& cell, const std::vector<std::string>& route, int wafers,
                  const OptimizerOptions& o, const CycleProgress& progress, Sequence sequence) {
  const auto started = std::chrono::steady_clock::now();
  o.validate();
  if (wafers < 1) throw InputError("--wafers must be at least 1 (got " + std::to_string(wafers) + ")");
  const Sequence run = sequence_of(cell, sequence);
  const RouteSteps steps = route_steps(cell, route);
  LotResult out = run == Sequence::kAuto   ? shorter_lot(cell, steps, wafers, o, progress)
                  : run == Sequence::kSwap ? swap_lot_of(cell, steps, wafers, o, progress)
                                           : backward_lot_of(cell, steps, wafers, o, progress);
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out.steady.evaluations = out.evaluations;
  out.steady.wall_time = out.wall_time;
  return out;
}

}  // namespace takt
