#include "takt/design/design_run.hpp"

#include <algorithm>
#include <array>

#include "shaped_design_run.hpp"
#include "takt/design/front_polish.hpp"
#include "takt/design/quintic_jerk_experiment.hpp"
#include "takt/design/shaped_design.hpp"
#include "takt/design/time_optimal_design.hpp"
#include "takt/error.hpp"
#include "takt/math/bisection.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

FrontTable front_table(const BezierDesignProblem& problem, const DesignResult& result) {
  FrontTable table;
  const auto names = problem.objective_names();
  table.columns = {names[0], names[1], "velocity", "accel_time"};
  for (size_t i = 0; i < problem.accel_bounds().ratio_min.size(); ++i)
    table.columns.push_back("accel_r" + std::to_string(i + 1));
  if (problem.asymmetric()) {
    table.columns.emplace_back("decel_time");
    for (size_t i = 0; i < problem.decel_bounds()->ratio_min.size(); ++i)
      table.columns.push_back("decel_r" + std::to_string(i + 1));
  }
  for (const DesignPoint& p : result.front) {
    // x is (x1, x2, …): the table puts the velocity before the accel time.
    std::vector<double> row = {p.objectives[0], p.objectives[1], p.x[1], p.x[0]};
    row.insert(row.end(), p.x.begin() + 2, p.x.end());
    if (problem.settling_objective()) row.push_back(problem.evaluate(p.x).travel_time);
    table.rows.push_back(std::move(row));
  }
  if (problem.settling_objective()) table.columns.emplace_back("travel_time");
  return table;
}

}  // namespace

namespace {

// The ramps of a time-optimal move that leave a mode at rest: an acceleration ramp of duration
// k/f averages the mode out. Seeds at the limits with the deceleration's ramps k = 1 … kCancelledPeriods
// periods of the first mode long, the acceleration's at its shortest or one or two periods; where
// such a seed breaks a limit the box does not hold (a rotary move's centripetal part), its
// accelerations scaled down until it keeps them.
constexpr int kCancelledPeriods = 4;
// Halvings of the accelerations' share that brings a seed within the limits.
constexpr int kFeasibleShareHalvings = 20;

std::vector<std::vector<double>> mode_cancelling_seeds(const TimeOptimalDesignProblem& problem,
                                                       const RobotModel& robot) {
  if (robot.modes.empty()) return {};
  const auto box = problem.bounds();
  const std::vector<double>&lo = box.first, &hi = box.second;
  const double period = 1.0 / robot.modes.front().frequency;
  const auto jerk_for = [&](double limit, double phase, std::size_t i) {
    return std::clamp(limit / phase, lo[i], hi[i]);
  };
  // The phases as set, the accelerations scaled by `share`.
  const auto at = [&](double share, double accel_periods, int k) {
    std::vector<double> x = hi;
    x[1] = std::max(lo[1], share * hi[1]);
    x[2] = std::max(lo[2], share * hi[2]);
    if (accel_periods > 0.0) x[3] = jerk_for(x[1], accel_periods * period, 3);
    x[4] = jerk_for(x[2], double(k) * period, 4);
    return x;
  };
  std::vector<std::vector<double>> seeds;
  for (const double accel_periods : {0.0, 1.0, 2.0}) {
    for (int k = 1; k <= kCancelledPeriods; ++k) {
      const auto fits = [&](double share) {
        return problem.evaluate(at(share, accel_periods, k)).feasible();
      };
      const double share =
          fits(1.0) ? 1.0 : bisect({kLowestLimitShare, 1.0}, fits, kFeasibleShareHalvings, 0.0).lo;
      seeds.push_back(at(share, accel_periods, k));
    }
  }
  return seeds;
}

// A Bezier design's settling valleys lie about half a mode period apart along each ramp's time: the
// search for the best also starts from NSGA-II's best with each ramp kShiftedHalfPeriods half
// periods of the first mode shorter and longer.
constexpr int kShiftedHalfPeriods = 3;

// Halvings of the blend in the search for a shifted seed's feasible shape.
constexpr int kBlendHalvings = 30;

// A shifted seed back within the limits its best sat on (a shorter ramp at the same velocity is
// steeper). First the ramp's shape, blended towards the box's lowest ratios by the least share that
// fits (a cubic ramp's lower ratio lowers its peak acceleration, and keeps the velocity the valley
// has); where no blend fits, the velocity falls with the ramp time instead, which keeps the ramp's
// accelerations as they were.
std::vector<double> within_limits(const BezierDesignProblem& problem, std::vector<double> x,
                                  const std::vector<double>& best, std::size_t ramp, std::size_t first_ratio,
                                  std::size_t ratios) {
  if (problem.evaluate(x).feasible()) return x;
  const std::vector<double>& lo = problem.bounds().first;
  const auto blend = [&](double share) {
    std::vector<double> b = x;
    for (std::size_t j = first_ratio; j < first_ratio + ratios; ++j) b[j] = x[j] + share * (lo[j] - x[j]);
    return b;
  };
  if (problem.evaluate(blend(1.0)).feasible()) {
    double fits = 1.0, breaks = 0.0;
    for (int i = 0; i < kBlendHalvings; ++i) {
      const double mid = 0.5 * (fits + breaks);
      (problem.evaluate(blend(mid)).feasible() ? fits : breaks) = mid;
    }
    return blend(fits);
  }
  if (x[ramp] < best[ramp])
    x[1] = std::clamp(best[1] * x[ramp] / best[ramp], lo[1], problem.bounds().second[1]);
  return x;
}

// The seeds of a Bezier design's search for the best, as shifted (for its populations, as they have
// always been seeded), and each brought back within the limits (the starts of a multi-start polish).
struct ShiftedSeeds {
  std::vector<std::vector<double>> seeds;
  std::vector<std::vector<double>> starts;
};

ShiftedSeeds period_shifted_seeds(const BezierDesignProblem& problem, const std::vector<double>& best,
                                  const RobotModel& robot) {
  if (robot.modes.empty()) return {};
  const auto [lo, hi] = problem.bounds();
  const double half_period = 0.5 / robot.modes.front().frequency;
  // x = (accel_time, velocity, accel ratios…, decel_time, decel ratios…): each ramp's time, first
  // ratio and ratio count.
  const std::size_t accel_ratios = problem.accel_bounds().ratio_min.size();
  std::vector<std::array<std::size_t, 3>> ramps = {{0, 2, accel_ratios}};
  if (problem.asymmetric())
    ramps.push_back({2 + accel_ratios, 3 + accel_ratios, problem.decel_bounds()->ratio_min.size()});
  ShiftedSeeds out;
  for (const auto& [time, first_ratio, ratios] : ramps) {
    for (int k = -kShiftedHalfPeriods; k <= kShiftedHalfPeriods; ++k) {
      if (k == 0) continue;
      std::vector<double> x = best;
      x[time] = std::clamp(best[time] + k * half_period, lo[time], hi[time]);
      out.starts.push_back(within_limits(problem, x, best, time, first_ratio, ratios));
      out.seeds.push_back(std::move(x));
    }
  }
  return out;
}

DesignRun run_time_optimal(const DesignSpec& spec, const std::string& source, const DesignProgress& progress,
                           const RobotModel& robot,
                           const std::shared_ptr<const SettlingObjective>& settling) {
  std::optional<TimeOptimalDesignProblem> problem;
  DesignResult result;
  try {
    problem.emplace(spec.limits, settling);
    result = design_nsga2(*problem, spec.optimizer, progress);
    if (settling)
      result = with_polished_best(*problem, spec.optimizer, std::move(result),
                                  mode_cancelling_seeds(*problem, robot));
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  const auto names = problem->objective_names();
  FrontTable front;
  front.columns = {names[0],       names[1], "velocity",   "acceleration",
                   "deceleration", "jerk",   "decel_jerk", "travel_time"};
  for (const DesignPoint& p : result.front) {
    std::vector<double> row = {p.objectives[0], p.objectives[1]};
    row.insert(row.end(), p.x.begin(), p.x.end());
    row.push_back(problem->profile(p.x).duration());
    front.rows.push_back(std::move(row));
  }
  const std::vector<double> knee_x = result.front[result.knee].x;
  const std::vector<double> best_x = result.front.front().x;  // the front is sorted by f1
  DesignRun run{.spec = spec,
                .result = std::move(result),
                .front = std::move(front),
                .knee = problem->profile(knee_x),
                .knee_limits = TimeOptimalDesignProblem::motion_limits(knee_x),
                .jerk_model = std::string(name_of(kJerkModels, DesignSpec::JerkModel::kExact)),
                .method = "time-optimal",
                .objective = std::string(name_of(kObjectives, DesignSpec::Objective::kMoveAndSettle)),
                .best_profile = problem->profile(best_x),
                .best_limits = TimeOptimalDesignProblem::motion_limits(best_x),
                .robot = robot};
  finish(run, settling);
  return run;
}

}  // namespace

DesignRun run_design(const DesignSpec& spec, const RobotModel& robot, const std::string& source,
                     const DesignProgress& progress) {
  std::shared_ptr<const SettlingObjective> settling;
  const bool shaped =
      spec.shaper != ShaperFamily::kNone || spec.profile == DesignSpec::ProfileKind::kTrapezoid;
  if (spec.objective == DesignSpec::Objective::kMoveAndSettle) {
    try {
      settling = std::make_shared<const SettlingObjective>(robot, spec.robust, spec.against);
    } catch (const InputError& e) {
      throw InputError(source + ": " + e.what());
    }
  }
  if (shaped) return run_shaped(spec, source, progress, robot, settling);
  if (spec.profile == DesignSpec::ProfileKind::kTimeOptimal)
    return run_time_optimal(spec, source, progress, robot, settling);
  BezierDesignProblem problem(spec.limits, spec.accel, spec.decel);
  if (settling) problem.use_settling_objective(settling);
  if (spec.jerk_model == DesignSpec::JerkModel::kResponseSurface) {
    // The paper's pooled model (Eq 10) of its 20-run experiment, fitted afresh from the ramp math.
    std::vector<std::vector<double>> z;
    std::vector<double> jerk;
    for (const auto& run : quintic_jerk_experiment()) {
      z.push_back(run.coded);
      jerk.push_back(run.grid_peak_jerk);
    }
    problem.use_jerk_surface({.surface = pool_response_surface(z, jerk),
                              .factors = {kPaperQuinticFactors.begin(), kPaperQuinticFactors.end()}});
  }
  const bool paper = spec.decel && spec.decel_method == DesignSpec::DecelMethod::kPaper;
  std::optional<PaperAsymmetricDesign> combined;
  DesignResult result;
  std::vector<double> knee_x;
  try {
    if (paper) {
      combined = design_paper_asymmetric(problem, spec.optimizer, progress);
      result = combined->accel_design;
      knee_x = combined->x;
    } else {
      result = design_nsga2(problem, spec.optimizer, progress);
      if (settling) {
        ShiftedSeeds shifted = period_shifted_seeds(problem, result.front.front().x, robot);
        result = with_polished_best(problem, spec.optimizer, std::move(result), std::move(shifted.seeds),
                                    shifted.starts);
      } else {
        result = with_polished_knee(problem, spec.optimizer, std::move(result));
      }
      knee_x = result.front[result.knee].x;
    }
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  // The front is sorted by f1; the paper's method's front is the accel design's, whose variables
  // lack the decel ramp: its best is its combined design.
  const std::vector<double> best_x = combined ? knee_x : result.front.front().x;
  FrontTable front;
  std::optional<FrontTable> decel_front;
  if (combined) {
    front = front_table(BezierDesignProblem(spec.limits, spec.accel, std::nullopt), result);
    decel_front =
        front_table(BezierDesignProblem(spec.limits, *spec.decel, std::nullopt), combined->decel_design);
  } else {
    front = front_table(problem, result);
  }
  DesignRun run{.spec = spec,
                .result = std::move(result),
                .paper = std::move(combined),
                .front = std::move(front),
                .decel_front = std::move(decel_front),
                .knee = Profile(problem.profile(knee_x)),
                .jerk_model = std::string(name_of(kJerkModels, problem.uses_jerk_surface()
                                                                   ? DesignSpec::JerkModel::kResponseSurface
                                                                   : DesignSpec::JerkModel::kExact)),
                .method = !spec.decel ? "symmetric" : (paper ? "paper" : "joint"),
                .objective = std::string(name_of(kObjectives, settling ? DesignSpec::Objective::kMoveAndSettle
                                                                       : DesignSpec::Objective::kJerk)),
                .best_profile = Profile(problem.profile(best_x)),
                .robot = robot};
  finish(run, settling);
  return run;
}

void finish(DesignRun& run, const std::shared_ptr<const SettlingObjective>& settling) {
  const Profile& knee = run.knee;
  const RobotModel& robot = run.robot;
  run.knee_settling = SettlingModel(robot).predict(knee);
  if (settling) run.knee_score = settling->score(knee);
  run.sensitivity = settling_sensitivity(knee, robot);
}

}  // namespace takt
