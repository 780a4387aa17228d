#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "takt/calibration/calibration.hpp"
#include "takt/report/figure.hpp"

namespace takt {

/// A calibration's fit.json (docs/calibration.md): parameters (name → value, std_error, ci95, start,
/// identifiable), noise, runs, cost, iterations, converged, identifiable, unidentifiable_parameters,
/// and how the fit was reached.
[[nodiscard]] nlohmann::ordered_json calibration_json(const CalibrationResult& result);

/// Per logged run, the measured and fitted tracking error (command − encoder), tip deflection and
/// tip acceleration, for the channels the run logged (figure ids fit_run_1, fit_run_2, …).
[[nodiscard]] std::vector<ReportFigure> calibration_figures(const CalibrationData& data,
                                                            const CalibrationResult& result);

}  // namespace takt
