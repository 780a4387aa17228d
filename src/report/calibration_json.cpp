#include "takt/report/calibration_json.hpp"

#include <algorithm>
#include <string>

#include "takt/report/result_json.hpp"
#include "takt/sim/simulation.hpp"

namespace takt {
namespace {

// A figure keeps at most about this many points per series (every k-th sample of a long log).
constexpr std::size_t kFigurePoints = 4000;

nlohmann::ordered_json parameter_json(const FittedParameter& p) {
  nlohmann::ordered_json j;
  j["value"] = json_number(p.value);
  j["std_error"] = optional_json(p.std_error);
  j["ci95"] = p.ci95
                  ? nlohmann::ordered_json::array({json_number(p.ci95->first), json_number(p.ci95->second)})
                  : nlohmann::ordered_json(nullptr);
  j["identifiable"] = p.identifiable;
  j["start"] = json_number(p.start);
  return j;
}

nlohmann::ordered_json run_json(const RunFit& r) {
  nlohmann::ordered_json j;
  j["name"] = r.name;
  j["encoder_rms"] = optional_json(r.encoder_rms);
  j["laser_rms"] = optional_json(r.laser_rms);
  j["encoder_r2"] = optional_json(r.encoder_r2);
  j["laser_r2"] = optional_json(r.laser_r2);
  if (r.accelerometer_rms) {
    j["accelerometer_rms"] = optional_json(r.accelerometer_rms);
    j["accelerometer_r2"] = optional_json(r.accelerometer_r2);
  }
  j["measured_settling_time"] = optional_json(r.measured_settling);
  j["predicted_settling_time"] = optional_json(r.predicted_settling);
  return j;
}

}  // namespace

nlohmann::ordered_json calibration_json(const CalibrationResult& result) {
  nlohmann::ordered_json out;
  nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
  for (const FittedParameter& p : result.parameters) parameters[p.name] = parameter_json(p);
  out["parameters"] = parameters;
  nlohmann::ordered_json noise;
  noise["laser"] = optional_json(result.noise.laser);
  noise["encoder"] = optional_json(result.noise.encoder);
  if (result.noise.accelerometer) noise["accelerometer"] = *result.noise.accelerometer;
  if (result.noise.impact) noise["impact"] = *result.noise.impact;
  out["noise"] = noise;
  out["runs"] = nlohmann::ordered_json::array();
  for (const RunFit& r : result.runs) out["runs"].push_back(run_json(r));
  out["cost"] = json_number(result.cost);
  out["iterations"] = result.iterations;
  out["converged"] = result.converged;
  out["identifiable"] = result.identifiable;
  out["unidentifiable_parameters"] = result.unidentifiable_parameters;
  out["reciprocal_condition"] = json_number(result.reciprocal_condition);
  out["residuals"] = result.residuals;
  out["chosen_start"] = result.chosen_start + 1;
  out["start_costs"] = nlohmann::ordered_json::array();
  for (const double c : result.start_costs) out["start_costs"].push_back(json_number(c));
  return out;
}

namespace {

// The fitted model's readings of a run beside the logged ones.
ReportFigure run_figure(const CalibrationRun& run, const ResponseTrace& fitted, double rate,
                        std::size_t index) {
  ReportFigure f;
  f.id = "fit_run_" + std::to_string(index);
  f.title = "Run " + std::to_string(index) + " (" + run.name + "): measured and fitted";
  f.caption = "The log of " + run.name + " and the fitted robot's noise-free response to the same command.";
  f.columns = {"t", "tracking_error", "tip", "tip_acceleration"};
  const std::size_t stride = std::max<std::size_t>(1, run.command.size() / kFigurePoints);
  const std::vector<double> acceleration = tip_acceleration(fitted.tip, rate);
  FigureSeries measured{"measured", FigureSeries::Style::kLines, {}};
  FigureSeries model{"fitted", FigureSeries::Style::kDashed, {}};
  const auto value = [](const std::vector<double>& v, std::size_t k) { return v.empty() ? 0.0 : v[k]; };
  for (std::size_t k = 0; k < run.command.size(); k += stride) {
    const double t = double(k) / rate, c = run.command[k].position;
    measured.points.push_back(
        {t, c - value(run.encoder, k), value(run.laser, k), value(run.accelerometer, k)});
    model.points.push_back({t, c - fitted.encoder[k], fitted.tip[k], acceleration[k]});
  }
  f.series = {measured, model};
  if (!run.encoder.empty()) f.panels.push_back({0, 1, "time [s]", "command − encoder [unit]"});
  if (!run.laser.empty()) f.panels.push_back({0, 2, "time [s]", "tip deflection [mm]"});
  if (!run.accelerometer.empty()) f.panels.push_back({0, 3, "time [s]", "tip acceleration [mm/s²]"});
  return f;
}

}  // namespace

std::vector<ReportFigure> calibration_figures(const CalibrationData& data, const CalibrationResult& result) {
  std::vector<ReportFigure> figures;
  for (std::size_t i = 0; i < data.runs.size(); ++i) {
    const CalibrationRun& run = data.runs[i];
    if (!run.has_log()) continue;
    figures.push_back(run_figure(run, trace_response(run.command, result.robot), result.robot.rate, i + 1));
  }
  return figures;
}

}  // namespace takt
