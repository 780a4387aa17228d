// Step 6: the paper's central composite experiment on the quintic peak jerk, and its two fits.
#include "../study_steps.hpp"

namespace takt::study {

ResponseSurfaceStudy run_response_surface(const StudyProgress& progress) {
  progress("response surface: the quintic peak-jerk experiment (20 runs)");
  ResponseSurfaceStudy s;
  s.runs = quintic_jerk_experiment();
  std::vector<std::vector<double>> z;
  std::vector<double> y;
  for (const auto& r : s.runs) {
    z.push_back(r.coded);
    y.push_back(r.grid_peak_jerk);
  }
  s.full = fit_response_surface(z, y);
  s.pooled = pool_response_surface(z, y);
  return s;
}

}  // namespace takt::study
