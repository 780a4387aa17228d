// Step 3: the asymmetric design under the tilt thresholds, by the paper's method and jointly.
#include "../study_steps.hpp"
#include "takt/design/front_polish.hpp"
#include "takt/design/paper_asymmetric.hpp"

namespace takt::study {

void add_asymmetric_designs(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  const StudyMove& move = *m.move;
  if (!move.asymmetric) return;
  const auto [accel_degree, decel_degree] = *move.asymmetric;
  const std::string pair = degree_name(accel_degree) + "-" + degree_name(decel_degree);
  const BezierDesignProblem problem(design_limits(move, m.limits.safe), default_ramp_bounds(accel_degree),
                                    default_ramp_bounds(decel_degree));
  progress("design " + move.name + ": " + pair + " Bezier, the paper's method");
  const PaperAsymmetricDesign paper_way = design_paper_asymmetric(problem, spec.optimizer);
  add_candidate(m, pair + " design (paper's method)",
                {Role::kAsymmetricPaperMethod, accel_degree, decel_degree}, Origin::kDesign,
                Profile(problem.profile(paper_way.x)));
  progress("design " + move.name + ": " + pair + " Bezier, joint optimization");
  DesignResult joint = with_polished_knee(problem, spec.optimizer, design_nsga2(problem, spec.optimizer));
  add_candidate(m, pair + " design (joint)", {Role::kAsymmetricJoint, accel_degree, decel_degree},
                Origin::kDesign, Profile(problem.profile(joint.front[joint.knee].x)));
  m.asymmetric_fronts.emplace_back(pair + " joint", std::move(joint));
}

}  // namespace takt::study
