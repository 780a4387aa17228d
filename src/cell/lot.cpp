#include "takt/cell/lot.hpp"

#include <chrono>

#include "cycle_schedule.hpp"
#include "leg_designs.hpp"
#include "takt/error.hpp"

namespace takt {

LotResult run_lot(const Cell& cell, const std::vector<std::string>& route, int wafers,
                  const OptimizerOptions& o, const CycleProgress& progress, Sequence sequence) {
  const auto started = std::chrono::steady_clock::now();
  o.validate();
  if (wafers < 1) throw InputError("--wafers must be at least 1 (got " + std::to_string(wafers) + ")");
  LotResult out;
  out.sequence = sequence_of(cell, sequence);
  if (out.sequence != Sequence::kBackward)
    throw InputError("--sequence " + std::string(name_of(kSequenceNames, out.sequence)) +
                     ": a lot in a dual-blade robot's swap sequence is not built yet (`takt cycle` runs its "
                     "steady cycle; docs/cell-spec.md, \"Lot\")");
  const RouteSteps steps = route_steps(cell, route);
  out.route = route;
  out.lot_size = wafers;
  // The steady cycle's legs first: the lot's start-up and drain add only the legs they alone run.
  LegDesigns designs(cell, o, progress);
  out.steady = steady_cycle(cell, steps, designs);
  out.steady.sequence = out.sequence;
  const std::vector<PlannedLeg> planned = backward_lot(steps, wafers);
  out.legs = legs_in_order(planned, designs);
  schedule_lot(steps, planned, cell.arm.rate, out);
  out.wafers_per_hour = kSecondsPerHour * wafers / out.makespan;
  out.evaluations = designs.evaluations();
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out.steady.evaluations = out.evaluations;
  out.steady.wall_time = out.wall_time;
  return out;
}

}  // namespace takt
