// Step 8 (beyond the paper): the cell's route, each leg's transfer designed and verified on its arm.
#include "../study_steps.hpp"
#include "takt/error.hpp"

namespace takt::study {
namespace {

// The route's first loaded leg (the robot runs the last one first) and its arm runs for the figures.
void add_plotted_leg(CellStudy& c) {
  const std::vector<CycleLeg>& legs = c.cycle.legs;
  for (std::size_t i = legs.size(); i-- > 0;) {
    if (!legs[i].leg.loaded) continue;
    c.plotted = i;
    c.designed_arm = with_arm_timeseries(c.spec->cell, legs[i].leg, legs[i].designed);
    c.sequential_arm = with_arm_timeseries(c.spec->cell, legs[i].leg, legs[i].sequential);
    return;
  }
}

}  // namespace

std::optional<CellStudy> study_cell(const StudySpec& spec, const StudyProgress& progress) {
  if (!spec.cell) return std::nullopt;
  progress("cell: designing the transfers of the route");
  try {
    CellStudy out{&*spec.cell, design_cycle(spec.cell->cell, spec.cell->route, spec.cell->search,
                                            [&](const std::string& leg) { progress("cell: " + leg); })};
    add_plotted_leg(out);
    return out;
  } catch (const InputError& e) {
    throw InputError("cell: " + std::string(e.what()));
  }
}

}  // namespace takt::study
