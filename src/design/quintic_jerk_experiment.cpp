#include "takt/design/quintic_jerk_experiment.hpp"

#include <algorithm>
#include <cmath>

#include "takt/error.hpp"
#include "takt/metrics/ramp_extrema.hpp"

namespace takt {

double grid_peak_jerk(const BezierRamp& ramp, double step) {
  if (!(step > 0.0 && step <= 1.0))
    throw InputError("step must lie in (0, 1] (got " + format_number(step) + ")");
  const auto n = static_cast<int>(std::llround(1.0 / step));
  double peak = 0.0;
  for (int k = 0; k <= n; ++k) {
    peak = std::max(peak, std::abs(ramp.state_at_parameter(std::min(1.0, k * step)).jerk));
  }
  return peak;
}

std::vector<JerkExperimentRun> quintic_jerk_experiment(const CentralCompositeDesign& design,
                                                       const std::array<CodedFactor, 3>& factors, double x1,
                                                       double x2) {
  if (design.factors != 3)
    throw InputError("the quintic experiment has 3 factors (got " + std::to_string(design.factors) + ")");
  std::vector<JerkExperimentRun> runs;
  for (const auto& z : design.points()) {
    JerkExperimentRun run;
    run.coded = z;
    for (size_t i = 0; i < 3; ++i) run.ratios[i] = factors[i].real(z[i]);
    const BezierRamp ramp({5, x1, {run.ratios.begin(), run.ratios.end()}}, x2, "accel");
    run.grid_peak_jerk = grid_peak_jerk(ramp);
    run.exact_peak_jerk = ramp_peak_jerk(ramp);
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace takt
