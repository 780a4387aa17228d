// Step 2: the S-curves matched to the Bezier profiles, the time-optimal S-curve and its shaped form.
#include <algorithm>
#include <cctype>
#include <memory>

#include "../study_steps.hpp"
#include "takt/profile/bezier_profile.hpp"
#include "takt/profile/scurve.hpp"
#include "takt/profile/shaped_profile.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt::study {
namespace {

// The paper's measured settling of its S-curves (Table 6: linear move, matched to its cubic and
// quintic), or none.
std::optional<double> paper_scurve_settling(const StudyMove& move, int degree) {
  if (move.paper != PaperMove::kLinear) return std::nullopt;
  if (degree == 3) return paper::kScurveCubicSettling;
  if (degree == 5) return paper::kScurveQuinticSettling;
  return std::nullopt;
}

// The Bezier profile an S-curve of `degree` matches: the paper's own where the move is the paper's,
// else the design; with its label.
const Candidate* matched_base(const MoveStudy& m, int degree) {
  return published(*m.move) ? find(m, {Role::kPublished, degree}) : find(m, {Role::kSymmetricDesign, degree});
}

void add_matched_scurves(const StudySpec& spec, MoveStudy& m) {
  const StudyMove& move = *m.move;
  // Copies: adding a candidate moves the others.
  std::vector<std::tuple<int, std::string, BezierProfile>> bases;
  for (int degree : move.degrees) {
    if (const Candidate* c = matched_base(m, degree))
      bases.emplace_back(degree, c->name, *c->profile.bezier());
  }
  for (const auto& [degree, base, b] : bases) {
    const double ramp = b.duration() - move.distance / b.velocity();
    add_candidate(m, "S-curve (" + base + ")", {Role::kMatchedSCurve, degree}, Origin::kComparator,
                  Profile(ProfileKind::kSCurve,
                          scurve_profile(move.distance, b.velocity(), {ramp, spec.scurve_jerk_fraction})),
                  paper_scurve_settling(move, degree));
  }
}

}  // namespace

void add_comparators(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  const StudyMove& move = *m.move;
  progress("comparators " + move.name + ": matched S-curves, time-optimal, " +
           std::string(to_string(spec.shaper)) + "-shaped");
  add_matched_scurves(spec, m);
  // The time-optimal S-curve under the same slip limits, with the jerk of the first design's knee.
  const double jerk = find(m, {Role::kSymmetricDesign, move.degrees.front()})->metrics.peak_jerk;
  const MotionLimits limits{.velocity = move.velocity,
                            .acceleration = m.limits.safe.acceleration,
                            .deceleration = m.limits.safe.deceleration,
                            .jerk = jerk,
                            .decel_jerk = jerk};
  const Profile optimal(ProfileKind::kTimeOptimal, time_optimal_profile(move.distance, limits));
  add_candidate(m, "time-optimal", {Role::kTimeOptimal}, Origin::kComparator, optimal);
  const ArmMode& mode = m.robot.modes.front();
  const InputShaper shaper{.kind = spec.shaper, .frequency = mode.frequency, .damping = mode.damping};
  std::string shaped_name = std::string(to_string(spec.shaper));
  std::transform(shaped_name.begin(), shaped_name.end(), shaped_name.begin(), ::toupper);
  add_candidate(m, "time-optimal + " + shaped_name, {Role::kShapedTimeOptimal}, Origin::kComparator,
                Profile(ShapedProfile(std::make_shared<const Profile>(optimal), shaper)));
}

}  // namespace takt::study
