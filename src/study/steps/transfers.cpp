// Step 8 (beyond the paper): the cell's route, each leg's transfer designed and verified on its arm.
#include "../study_steps.hpp"
#include "takt/error.hpp"

namespace takt::study {

std::optional<CellStudy> study_cell(const StudySpec& spec, const StudyProgress& progress) {
  if (!spec.cell) return std::nullopt;
  progress("cell: designing the transfers of the route");
  try {
    CellStudy out{&*spec.cell, design_cycle(spec.cell->cell, spec.cell->route, spec.cell->search,
                                            [&](const std::string& leg) { progress("cell: " + leg); })};
    return out;
  } catch (const InputError& e) {
    throw InputError("cell: " + std::string(e.what()));
  }
}

}  // namespace takt::study
