// Step 8 (beyond the paper): the cell's route, each leg's transfer designed and verified on its arm.
#include "../study_steps.hpp"
#include "takt/cell/motor_check.hpp"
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

// The worst motor-limit ratio of a motion on the linkage as it is; none (and why) off its reach.
std::optional<double> ratio_on(const PathSpec& motion, const Cell& linkage, std::optional<std::string>& why) {
  try {
    return check_motors(Path(motion), linkage)->worst_ratio();
  } catch (const InputError& e) {
    if (!why) why = e.what();
    return std::nullopt;
  }
}

LinkageStudy study_linkage(const CellStudy& c, const StudyProgress& progress) {
  const StudyLinkage& l = *c.spec->linkage;
  progress("cell: the route on the " + std::string(to_string(l.cell.kinematics.kind())) + " arm");
  LinkageStudy out{&l, design_cycle(l.cell, c.spec->route, l.search,
                                    [&](const std::string& leg) { progress("cell (linkage): " + leg); })};
  for (const CycleLeg& leg : c.cycle.legs)
    out.polar_leg_ratio.push_back(ratio_on(leg.designed.path, l.cell, out.unavailable));
  out.polar_cycle_ratio = ratio_on(c.cycle.trajectory, l.cell, out.unavailable);
  return out;
}

}  // namespace

std::optional<CellStudy> study_cell(const StudySpec& spec, const StudyProgress& progress) {
  if (!spec.cell) return std::nullopt;
  progress("cell: designing the transfers of the route");
  try {
    CellStudy out{&*spec.cell, design_cycle(spec.cell->cell, spec.cell->route, spec.cell->search,
                                            [&](const std::string& leg) { progress("cell: " + leg); })};
    add_plotted_leg(out);
    if (spec.cell->linkage) out.linkage = study_linkage(out, progress);
    if (spec.cell->cluster) out.cluster = study_cluster(*spec.cell->cluster, progress);
    return out;
  } catch (const InputError& e) {
    throw InputError("cell: " + std::string(e.what()));
  }
}

}  // namespace takt::study
