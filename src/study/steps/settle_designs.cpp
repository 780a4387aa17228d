// Step 7 (beyond the paper): designs for move-and-settle on the study's robot, nominal and robust.
#include "../study_steps.hpp"
#include "takt/design/design_run.hpp"

namespace takt::study {
namespace {

constexpr double kRobustSpread = 0.2;  // ±20 % of each mode's frequency
constexpr int kRobustPoints = 5;
constexpr const char* kSource = "study";  // what a design's errors are prefixed with

}  // namespace

RobustRange study_robust_range() {
  return RobustRange{
      .frequency_lo = 1.0 - kRobustSpread, .frequency_hi = 1.0 + kRobustSpread, .points = kRobustPoints};
}

void add_settle_designs(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  const StudyMove& move = *m.move;
  const int first_degree = move.degrees.front();
  DesignSpec d;
  d.limits = design_limits(move, m.limits.safe);
  d.accel = default_ramp_bounds(first_degree);
  d.optimizer = spec.optimizer;
  d.objective = DesignSpec::Objective::kMoveAndSettle;
  const std::string degree = degree_name(first_degree);
  progress("design " + move.name + ": " + degree + " Bezier for move-and-settle");
  const DesignRun nominal = run_design(d, m.robot, kSource);
  add_candidate(m, degree + " move-and-settle design", {Role::kSettleDesign, first_degree}, Origin::kDesign,
                nominal.best_profile);
  d.robust = study_robust_range();
  progress("design " + move.name + ": " + degree +
           " Bezier for the worst move-and-settle over ±20 % frequency");
  const DesignRun robust = run_design(d, m.robot, kSource);
  add_candidate(m, degree + " robust move-and-settle design", {Role::kRobustSettleDesign, first_degree},
                Origin::kDesign, robust.best_profile);
  progress("design " + move.name + ": time-optimal S-curve for move-and-settle");
  DesignSpec t = d;
  t.robust.reset();
  t.profile = DesignSpec::ProfileKind::kTimeOptimal;
  add_candidate(m, "time-optimal move-and-settle design", {Role::kTimeOptimalSettleDesign}, Origin::kDesign,
                run_design(t, m.robot, kSource).best_profile);
}

}  // namespace takt::study
