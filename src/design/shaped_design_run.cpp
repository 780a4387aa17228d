#include "shaped_design_run.hpp"

#include <algorithm>
#include <array>
#include <chrono>

#include "takt/design/front_polish.hpp"
#include "takt/design/population_search.hpp"
#include "takt/design/shaped_design.hpp"
#include "takt/design/time_optimal_design.hpp"
#include "takt/design/trapezoid_design.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

// The base family of a shaped or trapezoid design, scored without the settling objective.
std::shared_ptr<const DesignProblem> base_family(const DesignSpec& spec) {
  switch (spec.profile) {
    case DesignSpec::ProfileKind::kTimeOptimal:
      return std::make_shared<const TimeOptimalDesignProblem>(spec.limits, nullptr);
    case DesignSpec::ProfileKind::kTrapezoid:
      return std::make_shared<const TrapezoidDesignProblem>(spec.limits, nullptr);
    case DesignSpec::ProfileKind::kBezier:
      break;
  }
  return std::make_shared<const BezierDesignProblem>(spec.limits, spec.accel, spec.decel);
}

// A time-optimal comparator's jerk phases at the slip limits, in motor time constants: the box's
// fastest and three an engineer would also try by hand.
constexpr std::array<double, 4> kComparatorJerkPhases = {kShortestJerkPhase, 0.25, 0.5, 1.0};

// Every base through every shaper (none: unshaped) that the family can represent, as variables.
std::vector<std::vector<double>> encoded(const ShapedDesignProblem& problem,
                                         const std::vector<std::vector<double>>& bases,
                                         const std::vector<std::optional<InputShaper>>& shapers) {
  std::vector<std::vector<double>> out;
  for (const auto& base : bases) {
    for (const auto& shaper : shapers) {
      if (auto x = problem.encode(base, shaper)) out.push_back(std::move(*x));
    }
  }
  return out;
}

// The hand-built shaped comparators the family can represent: a limit-driven base at the slip
// limits (a time-optimal one at each of the jerk phases above), unshaped and through every tuned
// shaper at the first mode's nominal frequency and damping.
std::vector<std::vector<double>> comparator_seeds(const DesignSpec& spec, const ShapedDesignProblem& problem,
                                                  const RobotModel& robot) {
  if (spec.profile == DesignSpec::ProfileKind::kBezier || robot.modes.empty()) return {};
  const std::vector<double> at_limits = problem.base().bounds().second;
  std::vector<std::vector<double>> bases = {at_limits};
  if (spec.profile == DesignSpec::ProfileKind::kTimeOptimal) {
    // x = (velocity, acceleration, deceleration, jerk, decel_jerk); the box's top jerks are the
    // shortest phases.
    for (std::size_t i = 1; i < kComparatorJerkPhases.size(); ++i) {
      std::vector<double> x = at_limits;
      const double slower = kComparatorJerkPhases.front() / kComparatorJerkPhases[i];
      x[3] *= slower;
      x[4] *= slower;
      bases.push_back(std::move(x));
    }
  }
  std::vector<std::optional<InputShaper>> shapers = {std::nullopt};
  for (const auto& choice : kTunedShaperKinds) {
    InputShaper s;
    s.kind = choice.value;
    s.frequency = robot.modes.front().frequency;
    s.damping = robot.modes.front().damping;
    shapers.emplace_back(s);
  }
  return encoded(problem, bases, shapers);
}

// Seeds for a design robust to a drifting mode (docs/design-spec.md, "Shaped designs"). A ramp of
// acceleration lasting t_j averages it over t_j and so cancels a mode at 1/t_j: a time-optimal base
// whose ramps cancel the drift range's low end leaves its upper part to a shaper tuned there. The
// ramps' zeros are put at these shares of the range's lowest frequency, the shapers at these shares
// of the way from the nominal frequency to the highest, at the damping range's middle (the mode's
// damping without one), EI with these tolerances. The best of them, polished, joins the seeds; the others do
// at most kDriftSeeds.
constexpr std::array<double, 3> kDriftRampZeros = {0.97, 1.0, 1.03};
constexpr std::array<double, 3> kDriftShaperShares = {0.0, 0.25, 0.5};
constexpr std::array<double, 2> kDriftTolerances = {0.01, 0.03};
constexpr std::size_t kDriftSeeds = 8;

std::vector<std::vector<double>> drift_candidates(const DesignSpec& spec, const ShapedDesignProblem& problem,
                                                  const RobotModel& robot) {
  // A Bezier base has no limits to sit at (as for the comparators).
  if (spec.profile == DesignSpec::ProfileKind::kBezier || robot.modes.empty()) return {};
  const std::vector<double> at_limits = problem.base().bounds().second;
  std::vector<std::vector<double>> bases = {at_limits};
  const ShaperBox& box = problem.box();
  if (spec.profile == DesignSpec::ProfileKind::kTimeOptimal) {
    // x = (velocity, acceleration, deceleration, jerk, decel_jerk): a ramp lasts a / jerk.
    for (double share : kDriftRampZeros) {
      std::vector<double> x = at_limits;
      x[3] = x[1] * share * box.frequency_lo;
      x[4] = x[2] * share * box.frequency_lo;
      bases.push_back(std::move(x));
    }
  }
  std::vector<std::optional<InputShaper>> shapers;
  const double nominal = robot.modes.front().frequency;
  // The damping range's middle, or the mode's own damping where the range leaves it nominal.
  const double damping = spec.robust && spec.robust->damping
                             ? 0.5 * (spec.robust->damping->first + spec.robust->damping->second)
                             : robot.modes.front().damping;
  for (double share : kDriftShaperShares) {
    for (const auto& choice : kTunedShaperKinds) {
      InputShaper shaper{.kind = choice.value,
                         .frequency = nominal + share * (box.frequency_hi - nominal),
                         .damping = damping};
      if (shaper.kind != InputShaper::Kind::kEi) {
        shapers.push_back(shaper);
        continue;
      }
      for (double v : kDriftTolerances) {
        shaper.tolerance = v;
        shapers.push_back(shaper);
      }
    }
  }
  return encoded(problem, bases, shapers);
}

// The drift candidates ranked by the first objective (the robust move-and-settle); the best one
// polished first.
std::vector<std::vector<double>> drift_seeds(const DesignSpec& spec, const ShapedDesignProblem& problem,
                                             const RobotModel& robot) {
  const SearchProblem search = first_objective(problem);
  std::vector<std::pair<double, std::vector<double>>> ranked;
  for (auto& x : drift_candidates(spec, problem, robot))
    ranked.emplace_back(search.objective(x), std::move(x));
  if (ranked.empty()) return {};
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<double>> seeds = {
      polished(search, SearchResult{ranked.front().second, ranked.front().first, 0}, kPolishEvaluations).x};
  for (std::size_t i = 0; i < std::min(kDriftSeeds, ranked.size()); ++i) seeds.push_back(ranked[i].second);
  return seeds;
}

// One objective (a trapezoid base without [robust]): the best point of a seeded population search,
// as a front of one.
DesignResult single_objective(const ShapedDesignProblem& problem, const OptimizerOptions& options,
                              const std::vector<std::vector<double>>& seeds) {
  const auto start = std::chrono::steady_clock::now();
  const SearchProblem search = first_objective(problem);
  const SearchResult found = polished(search, population_search(search, options, seeds), kPolishEvaluations);
  const DesignEvaluation e = problem.evaluate(found.x);
  if (!e.feasible()) throw InputError("no feasible design found within the limits and the shaper's box");
  DesignResult result;
  result.front = {DesignPoint{found.x, e.objectives}};
  result.reference = {kHypervolumeReferenceScale * e.objectives[0],
                      kHypervolumeReferenceScale * e.objectives[1]};
  result.evaluations = found.evaluations;
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

FrontTable shaped_front(const ShapedDesignProblem& problem, const std::vector<std::string>& base_names,
                        const DesignResult& result) {
  FrontTable front;
  const auto names = problem.objective_names();
  front.columns = {names[0], names[1]};
  front.columns.insert(front.columns.end(), base_names.begin(), base_names.end());
  for (const std::string& n : problem.shaper_variable_names()) front.columns.push_back(n);
  front.columns.emplace_back("travel_time");
  for (const DesignPoint& p : result.front) {
    std::vector<double> row = {p.objectives[0], p.objectives[1]};
    row.insert(row.end(), p.x.begin(), p.x.end());
    row.push_back(problem.candidate_profile(p.x).duration());
    front.rows.push_back(std::move(row));
  }
  return front;
}

// The base's variables by name, in x's order.
std::vector<std::string> base_variable_names(const DesignSpec& spec) {
  switch (spec.profile) {
    case DesignSpec::ProfileKind::kTimeOptimal:
      return {"velocity", "acceleration", "deceleration", "jerk", "decel_jerk"};
    case DesignSpec::ProfileKind::kTrapezoid:
      return {"velocity", "acceleration", "deceleration"};
    case DesignSpec::ProfileKind::kBezier:
      break;
  }
  std::vector<std::string> names = {"accel_time", "velocity"};
  for (std::size_t i = 0; i < spec.accel.ratio_min.size(); ++i)
    names.push_back("accel_r" + std::to_string(i + 1));
  if (spec.decel) {
    names.emplace_back("decel_time");
    for (std::size_t i = 0; i < spec.decel->ratio_min.size(); ++i)
      names.push_back("decel_r" + std::to_string(i + 1));
  }
  return names;
}

DesignResult shaped_result(const DesignSpec& spec, const ShapedDesignProblem& problem,
                           const RobotModel& robot, const DesignProgress& progress) {
  std::vector<std::vector<double>> seeds = comparator_seeds(spec, problem, robot);
  if (spec.robust) {
    // The nominal design first: seeded in, the robust design can never be worse than it.
    DesignSpec nominal = spec;
    nominal.robust.reset();
    nominal.against = SettlingObjective::Against::kJerk;
    const ShapedDesignProblem nominal_problem(
        problem.base_shared(), spec.shaper, problem.box(), spec.limits,
        std::make_shared<const SettlingObjective>(robot, std::nullopt, nominal.against));
    seeds.push_back(shaped_result(nominal, nominal_problem, robot, {}).front.front().x);
    for (auto& x : drift_seeds(spec, problem, robot)) seeds.push_back(std::move(x));
  }
  if (spec.profile == DesignSpec::ProfileKind::kTrapezoid && !spec.robust)
    return single_objective(problem, spec.optimizer, seeds);
  return with_polished_best(problem, spec.optimizer, design_nsga2(problem, spec.optimizer, progress, seeds));
}

}  // namespace

DesignRun run_shaped(const DesignSpec& spec, const std::string& source, const DesignProgress& progress,
                     const RobotModel& robot, const std::shared_ptr<const SettlingObjective>& settling) {
  std::optional<ShapedDesignProblem> problem;
  DesignResult result;
  try {
    const ShaperBox box =
        spec.shaper == ShaperFamily::kNone ? ShaperBox{} : shaper_box(robot, spec.robust, spec.impulses);
    problem.emplace(base_family(spec), spec.shaper, box, spec.limits, settling);
    result = shaped_result(spec, *problem, robot, progress);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  const std::vector<double> knee_x = result.front[result.knee].x;
  const std::vector<double> best_x = result.front.front().x;  // the front is sorted by f1
  DesignRun run{.spec = spec,
                .front = shaped_front(*problem, base_variable_names(spec), result),
                .knee = problem->candidate_profile(knee_x),
                .knee_limits = problem->candidate_limits(knee_x),
                .jerk_model = std::string(name_of(kJerkModels, DesignSpec::JerkModel::kExact)),
                .method = std::string(name_of(kDesignProfileKinds, spec.profile)),
                .objective = std::string(name_of(kObjectives, DesignSpec::Objective::kMoveAndSettle)),
                .best_profile = problem->candidate_profile(best_x),
                .best_limits = problem->candidate_limits(best_x),
                .robot = robot};
  run.result = std::move(result);
  finish(run, settling);
  return run;
}

}  // namespace takt
