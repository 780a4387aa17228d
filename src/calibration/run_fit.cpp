#include "run_fit.hpp"

#include <cmath>

#include "residuals.hpp"
#include "takt/sim/settling_model.hpp"

namespace takt::calibration {
namespace {

// rms and R² of one channel's residuals against what was measured.
void channel_fit(const std::vector<double>& r, const std::vector<double>& measured,
                 std::optional<double>& rms, std::optional<double>& r2) {
  if (r.empty()) return;
  double ssr = 0.0, mean = 0.0, sst = 0.0;
  for (const double m : measured) mean += m;
  mean /= double(measured.size());
  for (std::size_t k = 0; k < r.size(); ++k) {
    ssr += r[k] * r[k];
    sst += (measured[k] - mean) * (measured[k] - mean);
  }
  rms = std::sqrt(ssr / double(r.size()));
  if (sst > 0.0) r2 = 1.0 - ssr / sst;
}

}  // namespace

std::optional<double> trace_settling_time(const std::vector<double>& tip, double rate, double end_of_move,
                                          double band) {
  if (tip.empty() || std::abs(tip.back()) > band) return std::nullopt;
  const auto first = static_cast<long long>(std::ceil(end_of_move * rate));
  for (auto k = static_cast<long long>(tip.size()) - 1; k >= first; --k) {
    if (std::abs(tip[std::size_t(k)]) > band) return std::max(0.0, double(k + 1) / rate - end_of_move);
  }
  return 0.0;
}

RunFit run_fit(const CalibrationRun& run, const RobotModel& robot) {
  RunFit fit;
  fit.name = run.name;
  if (!run.has_log()) {
    fit.measured_settling = run.settling_time;
    fit.predicted_settling = SettlingModel(robot).predict(*run.profile).settling_time;
    return fit;
  }
  const RunResiduals r = run_residuals(run, robot);
  channel_fit(r.encoder, run.encoder, fit.encoder_rms, fit.encoder_r2);
  channel_fit(r.laser, run.laser, fit.laser_rms, fit.laser_r2);
  channel_fit(r.accelerometer, run.accelerometer, fit.accelerometer_rms, fit.accelerometer_r2);
  if (!run.laser.empty()) {
    std::vector<double> model(run.laser.size());
    for (std::size_t k = 0; k < model.size(); ++k) model[k] = run.laser[k] + r.laser[k];
    const double band = robot.settling.band;
    fit.measured_settling = trace_settling_time(run.laser, robot.rate, run.end_of_move, band);
    fit.predicted_settling = trace_settling_time(model, robot.rate, run.end_of_move, band);
  }
  return fit;
}

}  // namespace takt::calibration
