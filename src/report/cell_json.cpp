#include "takt/report/cell_json.hpp"

#include <algorithm>
#include <cmath>

#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/report/result_json.hpp"
#include "takt/version.hpp"

namespace takt {
namespace {

constexpr double kPercent = 100.0;

double least_radius(const PathSpec& path) {
  double r = path.start[Axis::kR];
  for (const PathSegmentSpec& s : path.axes[Axis::kR]) r = std::min(r, s.target);
  return r;
}

// What a run was: its evaluations, wall time and search settings.
void add_run(nlohmann::ordered_json& out, long long evaluations, double wall_time,
             const OptimizerOptions& o) {
  out["evaluations"] = evaluations;
  out["wall_time"] = wall_time;
  out["seed"] = o.seed;
  out["population"] = o.population;
  out["generations"] = o.generations;
  out["threads"] = o.threads;
  out["takt_version"] = version();
}

// A frog-leg or SCARA arm's figures of a run: its worst motor-limit ratio and least fold.
void add_motor_figures(nlohmann::ordered_json& out, const TransferRun& run) {
  if (!run.motors) return;  // a polar cell's figures stay as they were
  out["motor_limit_ratio"] = run.motors->worst_ratio();
  out["min_fold"] = run.motors->extremes.min_fold;
}

// The references beside a design on a frog-leg or SCARA arm (docs/cell-spec.md).
void add_references(nlohmann::ordered_json& out, const std::optional<ScaledPolarReference>& reference,
                    const std::optional<PathLowerBound>& bound, double transfer_time) {
  if (bound) {
    out["path_lower_bound"] = bound->time;
    out["path_bound_intervals"] = bound->intervals;
  }
  if (!reference) return;
  const std::optional<double> time = reference->run.settled_time();
  out["scaled_polar_time"] = optional_json(time);
  out["scaled_polar_factor"] = reference->factor;
  out["arm_saving_percent"] =
      time ? nlohmann::ordered_json((1.0 - transfer_time / *time) * kPercent) : nlohmann::ordered_json();
  if (reference->run.not_settled) out["scaled_polar_unavailable"] = *reference->run.not_settled;
}

}  // namespace

void add_motors_json(nlohmann::ordered_json& out, const std::optional<MotorCheck>& check) {
  if (!check) {
    out["motors"] = nullptr;
    out["motor_limits_ok"] = nullptr;
    out["min_fold"] = nullptr;
    return;
  }
  nlohmann::ordered_json motors;
  for (std::size_t m = 0; m < kMotors; ++m) {
    const MotorPeaks& p = check->extremes.motors[m];
    motors[std::to_string(m + 1)] = {{"peak_velocity", p.velocity},
                                     {"peak_acceleration", p.acceleration},
                                     {"peak_jerk", p.jerk},
                                     {"limit_ratio", check->limit_ratio[m]}};
  }
  out["motors"] = std::move(motors);
  out["motor_limits_ok"] = check->limits_ok();
  out["min_fold"] = check->extremes.min_fold;
}

nlohmann::ordered_json transfer_run_json(const TransferRun& run) {
  nlohmann::ordered_json out;
  out["transfer_time"] = optional_json(run.settled_time());
  out["travel_time"] = run.travel_time;
  out["settling_time"] = json_number(run.settling_time);
  out["stroke_time"] = run.stroke_time;
  out["min_slip_margin"] = run.min_slip_margin ? nlohmann::ordered_json(*run.min_slip_margin) : nullptr;
  out["peak_wafer_acceleration"] = run.peak_wafer_acceleration;
  out["keep_out_ok"] = run.keep_out.ok;
  if (!run.keep_out.ok) out["keep_out_violation"] = run.keep_out.violation;
  out["retract_radius"] = least_radius(run.path);
  out["residual_peak"] = run.arm.residual_magnitude;
  add_motor_figures(out, run);
  if (run.not_settled) out["not_settled"] = *run.not_settled;
  return out;
}

nlohmann::ordered_json arm_run_json(const ArmRun& run, const Path& path) {
  const WaferExtremes e = wafer_extremes(path);
  nlohmann::ordered_json out;
  out["travel_time"] = path.duration();
  out["settling_time"] = run.settling_time ? nlohmann::ordered_json(*run.settling_time) : nullptr;
  out["move_and_settle"] =
      run.settling_time ? nlohmann::ordered_json(path.duration() + *run.settling_time) : nullptr;
  out["residual_peak"] = run.residual_magnitude;
  nlohmann::ordered_json residual, tracking;
  for (const Direction d : kAllDirections)
    residual[std::string(to_string(d))] = run.residual_peak[std::size_t(d)];
  for (const Axis a : kAllAxes) tracking[std::string(to_string(a))] = run.max_tracking_error[a];
  out["residual"] = residual;
  out["max_tracking_error"] = tracking;
  out["min_slip_margin"] = std::isfinite(e.min_margin) ? nlohmann::ordered_json(e.min_margin) : nullptr;
  out["slip_ok"] = !(e.min_margin < path.wafer().safety_factor);
  out["peak_wafer_acceleration"] = e.peak_acceleration;
  out["simulated_peak_wafer_acceleration"] = run.peak_wafer_acceleration;
  out["simulated_min_slip_margin"] =
      std::isfinite(run.min_slip_margin) ? nlohmann::ordered_json(run.min_slip_margin) : nullptr;
  return out;
}

namespace {

// Per chamber holding wafers: the longest wait of a processed wafer there and its limit.
nlohmann::ordered_json residency_json(const std::vector<StationResidency>& stations) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const StationResidency& r : stations)
    out[r.station] = {{"longest_wait", r.longest_wait}, {"limit", optional_json(r.limit)}};
  return out;
}

nlohmann::ordered_json steps_json(const std::vector<StepLoad>& steps) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const StepLoad& s : steps) {
    nlohmann::ordered_json step;
    step["step"] = s.step;
    step["stations"] = s.stations;
    step["chambers"] = s.stations.size();
    step["process_time"] = s.process_time;
    step["robot_work"] = optional_json(s.robot_work);
    step["workload"] = optional_json(s.workload);
    out.push_back(step);
  }
  return out;
}

// How the cycle is served and scheduled: its sequence, its period, its steps' loads, the robot's
// waits and the residency limits (docs/cell-spec.md, "Cycle").
void add_schedule(nlohmann::ordered_json& out, const CycleResult& c) {
  out["sequence"] = name_of(kSequenceNames, c.sequence);
  out["blades"] = c.blades;
  out["wafers_per_period"] = c.wafers_per_period;
  out["period_time"] = c.period_time;
  out["steps"] = steps_json(c.steps);
  out["robot_waits"] = nlohmann::ordered_json::array();
  for (const RobotWait& w : c.robot_waits)
    out["robot_waits"].push_back({{"before_leg", w.before_leg}, {"at", w.at}, {"wait", w.wait}});
  out["residency_cost"] = c.residency_cost;
  out["residency"] = residency_json(c.residency);
  out["residency_ok"] = c.residency_ok;
  if (c.options.empty()) return;
  nlohmann::ordered_json options;
  for (const SequenceOption& o : c.options) {
    const std::string name(name_of(kSequenceNames, o.sequence));
    options[name] = o.cycle_time
                        ? nlohmann::ordered_json{{"cycle_time", *o.cycle_time},
                                                 {"wafers_per_hour", kSecondsPerHour / *o.cycle_time}}
                        : nlohmann::ordered_json{{"unavailable", o.unavailable}};
  }
  out["sequences"] = options;
}

// A swap leg's own figures beside a transfer's: each blade's settling and wafer, by blade name.
void add_swap_figures(nlohmann::ordered_json& l, const SwapDesign& d, std::size_t picker) {
  const SwapRun& r = d.designed;
  l["pick_settling_time"] = r.pick_settling;
  l["place_settling_time"] = r.place_settling;
  l["pick_entry_time"] = r.a_enters;      // the picking blade passes the station's clearance
  l["place_time"] = r.carried[1].second;  // the placed wafer is down
  const std::size_t placer = 1 - picker;
  l["min_slip_margin_per_blade"] = {{std::string(kBladeNames[picker]), r.min_slip_margin[0]},
                                    {std::string(kBladeNames[placer]), r.min_slip_margin[1]}};
}

}  // namespace

nlohmann::ordered_json cycle_json(const CycleResult& c, const OptimizerOptions& o) {
  nlohmann::ordered_json out;
  out["route"] = c.route;
  out["legs"] = nlohmann::ordered_json::array();
  for (const CycleLeg& leg : c.legs) {
    nlohmann::ordered_json l;
    l["from"] = leg.leg.from.name;
    l["to"] = leg.leg.to.name;
    l["loaded"] = leg.leg.loaded;
    l["kind"] = leg.kind;
    l["blade"] = leg.blade;
    l["transfer_time"] = leg.designed.transfer_time;
    l["start_time"] = leg.start_time;
    l["sequential_time"] = optional_json(leg.sequential.settled_time());
    l["travel_time"] = leg.designed.travel_time;
    l["settling_time"] = leg.designed.settling_time;
    l["min_slip_margin"] =
        leg.designed.min_slip_margin ? nlohmann::ordered_json(*leg.designed.min_slip_margin) : nullptr;
    l["keep_out_ok"] = leg.designed.keep_out.ok;
    if (leg.swap) add_swap_figures(l, *leg.swap, leg.picker);
    add_motor_figures(l, leg.designed);
    add_references(l, leg.scaled_polar, leg.path_lower_bound, leg.designed.transfer_time);
    out["legs"].push_back(l);
  }
  out["robot_cycle_time"] = c.robot_cycle_time;
  out["sequential_robot_cycle_time"] = optional_json(c.sequential_robot_cycle_time);
  nlohmann::ordered_json exchange, process;
  for (const StationExchange& e : c.exchange) {
    exchange[e.station] = e.exchange;
    process[e.station] = e.process_time;
  }
  out["exchange"] = exchange;
  out["process_time"] = process;
  out["bottleneck"] = c.bottleneck;
  out["cycle_time"] = c.cycle_time;
  out["wafers_per_hour"] = c.wafers_per_hour;
  add_schedule(out, c);
  add_run(out, c.evaluations, c.wall_time, o);
  return out;
}

namespace {

// A swap's figures per blade: {"A": …, "B": …}.
nlohmann::ordered_json per_blade(const std::array<double, kBlades>& values) {
  nlohmann::ordered_json out;
  for (std::size_t i = 0; i < kBlades; ++i)
    out[std::string(kBladeNames[i])] = std::isfinite(values[i]) ? nlohmann::ordered_json(values[i]) : nullptr;
  return out;
}

nlohmann::ordered_json swap_run_json(const SwapRun& run, const SlipCondition& wafer) {
  nlohmann::ordered_json out;
  out["swap_time"] = optional_json(run.not_settled ? std::nullopt : std::optional<double>(run.swap_time));
  out["pick_settling_time"] =
      optional_json(std::isfinite(run.pick_settling) ? std::optional(run.pick_settling) : std::nullopt);
  out["place_settling_time"] =
      optional_json(std::isfinite(run.place_settling) ? std::optional(run.place_settling) : std::nullopt);
  out["min_slip_margin"] = per_blade(run.min_slip_margin);
  out["slip_ok"] = !(std::min(run.min_slip_margin[0], run.min_slip_margin[1]) < wafer.safety_factor);
  out["peak_wafer_acceleration"] = per_blade(run.peak_wafer_acceleration);
  out["keep_out_ok"] = run.keep_out.ok;
  if (!run.keep_out.ok) out["keep_out_violation"] = run.keep_out.violation;
  if (run.not_settled) out["not_settled"] = *run.not_settled;
  return out;
}

}  // namespace

nlohmann::ordered_json swap_summary_json(const Cell& cell, const SwapDesign& d, const OptimizerOptions& o) {
  nlohmann::ordered_json out;
  out["station"] = d.leg.station.name;
  out["swap_time"] = d.designed.swap_time;
  const std::optional<double> sequential =
      d.sequential.not_settled ? std::nullopt : std::optional<double>(d.sequential.swap_time);
  out["sequential_time"] = optional_json(sequential);
  out["saving_percent"] =
      optional_json(sequential ? std::optional<double>((1.0 - d.designed.swap_time / *sequential) * kPercent)
                               : std::nullopt);
  const nlohmann::ordered_json designed = swap_run_json(d.designed, cell.wafer);
  for (const auto& [key, value] : designed.items()) {
    if (key != "swap_time") out[key] = value;
  }
  out["theta_a"] = d.leg.theta_a;
  out["theta_b"] = d.leg.theta_b;
  out["blades"] = nlohmann::ordered_json::object();
  for (const Blade& b : cell.blades) out["blades"][b.name] = {{"angle", b.angle}, {"height", b.height}};
  out["sequential"] = swap_run_json(d.sequential, cell.wafer);
  add_run(out, d.evaluations, d.wall_time, o);
  return out;
}

nlohmann::ordered_json lot_json(const LotResult& lot, const OptimizerOptions& o) {
  nlohmann::ordered_json out;
  out["route"] = lot.route;
  out["sequence"] = name_of(kSequenceNames, lot.sequence);
  out["blades"] = lot.blades;
  out["lot_size"] = lot.lot_size;
  out["makespan"] = lot.makespan;
  out["first_wafer_out"] = lot.first_wafer_out;
  out["steady_cycle_time"] = lot.steady.cycle_time;
  out["wafers_per_hour"] = lot.wafers_per_hour;
  out["steady_wafers_per_hour"] = lot.steady.wafers_per_hour;
  out["wafers_per_period"] = lot.steady.wafers_per_period;
  out["period_time"] = lot.steady.period_time;
  out["bottleneck"] = lot.steady.bottleneck;
  out["steps"] = steps_json(lot.steady.steps);
  out["wafers"] = nlohmann::ordered_json::array();
  for (const LotWafer& w : lot.wafers)
    out["wafers"].push_back(
        {{"wafer", w.wafer}, {"start", w.start}, {"end", w.end}, {"longest_wait", w.longest_wait}});
  out["residency"] = residency_json(lot.residency);
  out["residency_ok"] = lot.residency_ok;
  if (!lot.steady.options.empty()) {
    nlohmann::ordered_json options;
    for (const SequenceOption& o : lot.steady.options) {
      options[std::string(name_of(kSequenceNames, o.sequence))] =
          o.makespan
              ? nlohmann::ordered_json{{"makespan", *o.makespan},
                                       {"wafers_per_hour", kSecondsPerHour * lot.lot_size / *o.makespan},
                                       {"steady_cycle_time", optional_json(o.cycle_time)}}
              : nlohmann::ordered_json{{"unavailable", o.unavailable}};
    }
    out["sequences"] = options;
  }
  out["legs"] = nlohmann::ordered_json::array();
  for (const CycleLeg& leg : lot.legs) {
    nlohmann::ordered_json l{{"from", leg.leg.from.name},
                             {"to", leg.leg.to.name},
                             {"kind", leg.kind},
                             {"blade", leg.blade},
                             {"transfer_time", leg.designed.transfer_time}};
    if (leg.half != SwapHalf::kBoth) l["half"] = leg.half == SwapHalf::kPick ? "pick" : "place";
    out["legs"].push_back(l);
  }
  add_run(out, lot.evaluations, lot.wall_time, o);
  return out;
}

nlohmann::ordered_json transfer_summary_json(const TransferDesign& d, const OptimizerOptions& o) {
  nlohmann::ordered_json out;
  out["from"] = d.leg.from.name;
  out["to"] = d.leg.to.name;
  out["loaded"] = d.leg.loaded;
  out["transfer_time"] = d.designed.transfer_time;
  const std::optional<double> sequential = d.sequential.settled_time();
  out["sequential_time"] = optional_json(sequential);
  // An unsettled reference: the saving against its travel alone, which bounds the true saving below.
  const double basis = sequential.value_or(d.sequential.travel_time);
  out["saving_percent"] = (1.0 - d.designed.transfer_time / basis) * kPercent;
  out["saving_basis"] = sequential ? "sequential_time" : "sequential_travel_time";
  const nlohmann::ordered_json designed = transfer_run_json(d.designed);
  for (const auto& [key, value] : designed.items()) {
    if (key != "transfer_time") out[key] = value;
  }
  out["theta_start"] = d.leg.start[Axis::kTheta];
  out["theta_target"] = d.leg.theta_target;
  out["stations_passed"] = nlohmann::ordered_json::array();
  for (const Station& s : d.leg.passed) out["stations_passed"].push_back(s.name);
  add_references(out, d.scaled_polar, d.path_lower_bound, d.designed.transfer_time);
  out["sequential"] = transfer_run_json(d.sequential);
  if (d.scaled_polar) out["scaled_polar"] = transfer_run_json(d.scaled_polar->run);
  add_run(out, d.evaluations, d.wall_time, o);
  return out;
}

}  // namespace takt
