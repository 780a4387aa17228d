#include "takt/report/result_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "takt/coordinated/move_metrics.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/version.hpp"

namespace takt {

namespace {

// The figures of a move or a path (both have a move file's keys).
template <class Motion>
nlohmann::ordered_json motion_figures_json(const Motion& move, std::string_view kind, Sync sync) {
  const MoveMetrics m = compute_move_metrics(move);
  nlohmann::ordered_json out;
  out["kind"] = kind;
  out["travel_time"] = m.travel_time;
  out["sync"] = name_of(kSyncs, sync);
  nlohmann::ordered_json axes;
  for (const Axis a : kAllAxes) {
    const AxisMetrics& x = m.axes[a];
    axes[std::string(to_string(a))] = {{"start_time", x.start_time},
                                       {"travel_time", x.travel_time},
                                       {"distance", x.distance},
                                       {"peak_velocity", x.peak_velocity},
                                       {"peak_acceleration", x.peak_acceleration},
                                       {"peak_deceleration", x.peak_deceleration},
                                       {"peak_jerk", json_number(x.peak_jerk)}};
  }
  out["axes"] = axes;
  out["peak_wafer_acceleration"] = m.peak_wafer_acceleration;
  out["peak_wafer_acceleration_time"] = m.peak_wafer_acceleration_time;
  out["slip_limit"] = m.slip_limit;
  out["min_slip_margin"] = m.min_slip_margin ? nlohmann::ordered_json(*m.min_slip_margin) : nullptr;
  out["slip_ok"] = m.slip_ok;
  out["friction_coefficient"] = move.wafer().friction_coefficient;
  out["safety_factor"] = move.wafer().safety_factor;
  return out;
}

}  // namespace

nlohmann::ordered_json move_metrics_json(const Move& move) {
  return motion_figures_json(move, "move", move.sync());
}

nlohmann::ordered_json path_metrics_json(const Path& path) {
  nlohmann::ordered_json out = motion_figures_json(path, "path", Sync::kNone);
  for (const Axis a : kAllAxes) out["axes"][std::string(to_string(a))]["segments"] = path.segments(a).size();
  return out;
}

nlohmann::ordered_json blade_path_metrics_json(const BladePaths& paths, const BladeSpans& carried) {
  nlohmann::ordered_json out;
  out["kind"] = "path";
  double duration = 0.0;
  nlohmann::ordered_json blades = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < kBlades; ++i) {
    const PathSpec& spec = i == 0 ? paths.a : paths.b;
    const Path path(spec);
    duration = std::max(duration, path.duration());
    nlohmann::ordered_json b = path_metrics_json(path);
    double least = std::numeric_limits<double>::infinity(), peak = 0.0;
    nlohmann::ordered_json spans = nlohmann::ordered_json::array();
    for (const auto& [from, until] : carried[i]) {
      spans.push_back({from, until});
      if (until <= from) continue;
      const WaferExtremes e = wafer_extremes(Path(path_part(spec, from, until)));
      least = std::min(least, e.min_margin);
      peak = std::max(peak, e.peak_acceleration);
    }
    b["carried"] = spans;
    b["carried_min_slip_margin"] = std::isfinite(least) ? nlohmann::ordered_json(least) : nullptr;
    b["carried_peak_wafer_acceleration"] = peak;
    b["carried_slip_ok"] = !(least < spec.wafer.safety_factor);
    blades[std::string(kBladeNames[i])] = std::move(b);
  }
  out["duration"] = duration;
  out["blades"] = std::move(blades);
  return out;
}

nlohmann::ordered_json move_design_summary_json(const MoveDesign& d, const OptimizerOptions& o) {
  constexpr double kPercent = 100.0;
  nlohmann::ordered_json out;
  out["travel_time"] = d.travel_time;
  out["sequential_time"] = d.sequential_time;
  out["synchronized_time"] = d.synchronized_time;
  out["saving_percent"] = (1.0 - d.travel_time / d.sequential_time) * kPercent;
  out["min_slip_margin"] = json_number(d.min_slip_margin);
  out["evaluations"] = d.evaluations;
  out["wall_time"] = d.wall_time;
  out["seed"] = o.seed;
  std::vector<std::pair<double, std::string>> order;  // the sequential move's axes by start time
  for (const Axis a : kAllAxes) {
    if (d.sequential.axes[a]) order.emplace_back(d.sequential.axes[a]->offset, std::string(to_string(a)));
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  for (const auto& [offset, name] : order) names.push_back(name);
  out["sequential_order"] = names;
  out["synchronized_scale"] = d.synchronized_scale;
  out["synchronized_saving_percent"] = (1.0 - d.synchronized_time / d.sequential_time) * kPercent;
  out["population"] = o.population;
  out["generations"] = o.generations;
  out["threads"] = o.threads;
  out["takt_version"] = version();
  return out;
}

nlohmann::ordered_json json_number(double value) {
  if (std::isfinite(value)) return value;
  return nullptr;
}

nlohmann::ordered_json optional_json(const std::optional<double>& value) {
  return value ? json_number(*value) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json metrics_json(const Profile& profile) {
  const ProfileMetrics m = compute_metrics(profile);
  nlohmann::ordered_json out;
  out["kind"] = std::string(to_string(profile.kind()));
  out["travel_time"] = m.travel_time;
  out["distance"] = m.distance;
  out["peak_velocity"] = m.peak_velocity;
  out["peak_acceleration"] = m.peak_acceleration;
  out["peak_deceleration"] = m.peak_deceleration;
  out["peak_jerk"] = json_number(m.peak_jerk);
  out["accel_time"] = m.accel_time;
  out["cruise_time"] = m.cruise_time;
  out["decel_time"] = m.decel_time;
  if (!profile.rest_to_rest()) {
    const auto rates = [](const State& s) {
      return nlohmann::ordered_json{{"velocity", s.velocity}, {"acceleration", s.acceleration}};
    };
    out["brake_time"] = m.brake_time;
    out["start"] = rates(profile.start_state());
    out["target"] = rates(profile.end_state());
  }
  if (const ShapedProfile* s = profile.shaped()) {
    out["shaper"] = shaper_json(s->shaper());
    out["shaper"]["added_time"] = s->impulses().duration();
  }
  return out;
}

nlohmann::ordered_json shaper_json(const InputShaper& shaper) {
  nlohmann::ordered_json out;
  out["kind"] = std::string(to_string(shaper.kind));
  if (shaper.kind == InputShaper::Kind::kImpulses) {
    const ShaperImpulses& i = shaper.impulses;
    out["times"] = std::vector<double>(i.time.begin(), i.time.begin() + i.count);
    out["amplitudes"] = std::vector<double>(i.amplitude.begin(), i.amplitude.begin() + i.count);
    return out;
  }
  out["frequency"] = shaper.frequency;
  out["damping"] = shaper.damping;
  if (shaper.kind == InputShaper::Kind::kEi) out["tolerance"] = shaper.tolerance;
  return out;
}

nlohmann::ordered_json simulation_json(const SimulationResult& r) {
  nlohmann::ordered_json out;
  out["travel_time"] = r.travel_time;
  out["settling_time"] = r.settling_time ? json_number(*r.settling_time) : nullptr;
  out["settled"] = r.settling_time.has_value();
  out["move_and_settle"] = r.move_and_settle() ? json_number(*r.move_and_settle()) : nullptr;
  out["residual_peak"] = r.residual_peak;
  out["max_tracking_error"] = r.max_tracking_error;
  out["wafer_slip"] = r.wafer_slip;
  out["peak_wafer_acceleration"] = r.peak_wafer_acceleration;
  out["repeats"] = r.repeats;
  out["repeat_settling_times"] = nlohmann::ordered_json::array();
  for (const auto& s : r.repeat_settling_times)
    out["repeat_settling_times"].push_back(s ? json_number(*s) : nullptr);
  return out;
}

namespace {

const std::string kReferenceRule =
    format_number(kHypervolumeReferenceScale) + " x the front's largest travel_time and peak_jerk";

void add_front(nlohmann::ordered_json& summary, const DesignRun& run) {
  const DesignResult& result = run.result;
  const DesignSpec& spec = run.spec;
  summary["knee"] = metrics_json(run.knee);
  summary["method"] = run.method;
  summary["jerk_model"] = run.jerk_model;
  summary["knee_index"] = result.knee;
  summary["front_size"] = result.front.size();
  summary["hypervolume"] = result.hypervolume;
  summary["reference_point"] = {result.reference[0], result.reference[1]};
  summary["reference_rule"] = kReferenceRule;
  summary["evaluations"] = result.evaluations + (run.paper ? run.paper->decel_design.evaluations : 0);
  summary["seed"] = spec.optimizer.seed;
  summary["population"] = spec.optimizer.population;
  summary["generations"] = spec.optimizer.generations;
  summary["threads"] = spec.optimizer.threads;
  summary["wall_time"] = result.wall_time + (run.paper ? run.paper->decel_design.wall_time : 0.0);
  summary["limits"] = {{"distance", spec.limits.distance},
                       {"velocity", spec.limits.velocity},
                       {"motor_time_constant", spec.limits.motor_time_constant},
                       {"acceleration", spec.limits.acceleration},
                       {"deceleration", spec.limits.deceleration},
                       {"rotary", spec.limits.rotary}};
  if (run.paper) {
    const DesignPoint& pick = run.paper->decel_design.front[run.paper->decel_pick];
    summary["decel_pick"] = {{"index", run.paper->decel_pick},
                             {"velocity", pick.x[1]},
                             {"decel_time", pick.x[0]},
                             {"travel_time", pick.objectives[0]},
                             {"peak_jerk", pick.objectives[1]}};
  }
}

void add_settling(nlohmann::ordered_json& summary, const DesignRun& run) {
  const DesignSpec& spec = run.spec;
  summary["objective"] = run.objective;
  summary["profile"] = std::string(name_of(kDesignProfileKinds, spec.profile));
  if (spec.shaper != ShaperFamily::kNone) {
    summary["shaper_family"] = std::string(name_of(kShaperFamilies, spec.shaper));
    const ShapedProfile* shaped = run.best_profile.shaped();
    summary["shaper"] = shaped ? shaper_json(shaped->shaper()) : nlohmann::ordered_json(nullptr);
  }
  summary["knee"]["settling_time"] = run.knee_settling.settling_time
                                         ? json_number(*run.knee_settling.settling_time)
                                         : nlohmann::ordered_json(nullptr);
  if (!run.knee_score) return;
  summary["knee"]["move_and_settle"] = run.knee_score->nominal;
  if (spec.robust) summary["knee"]["robust_move_and_settle"] = run.knee_score->robust;
  const auto& best = run.front.rows[run.best];
  summary["best"] = {{"index", run.best}, {run.front.columns[0], best[0]}, {run.front.columns[1], best[1]}};
  if (!spec.robust) return;
  summary["robust"] = {{"frequency_range", {spec.robust->frequency_lo, spec.robust->frequency_hi}},
                       {"mode", name_of(kRobustModes, spec.robust->mode)},
                       {"points", spec.robust->points},
                       {"against", name_of(kAgainstChoices, spec.against)}};
  if (spec.robust->damping)
    summary["robust"]["damping_range"] = {spec.robust->damping->first, spec.robust->damping->second};
}

}  // namespace

nlohmann::ordered_json design_summary_json(const DesignRun& run) {
  nlohmann::ordered_json summary;
  add_front(summary, run);
  add_settling(summary, run);
  summary["takt_version"] = version();
  return summary;
}

}  // namespace takt
