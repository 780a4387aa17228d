#pragma once
// Internal to src/design: a shaped or trapezoid design run (docs/design-spec.md, "Shaped designs"),
// and the figures every design run ends with.
#include <memory>
#include <string>

#include "takt/design/design_run.hpp"

namespace takt {

/// The knee's settling, score and sensitivity on the run's robot.
void finish(DesignRun& run, const std::shared_ptr<const SettlingObjective>& settling);

/// A design whose base is composed with a shaper family, or a trapezoid design. Throws InputError
/// prefixed with `source`.
[[nodiscard]] DesignRun run_shaped(const DesignSpec& spec, const std::string& source,
                                   const DesignProgress& progress, const RobotModel& robot,
                                   const std::shared_ptr<const SettlingObjective>& settling);

}  // namespace takt
