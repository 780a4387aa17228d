// Step 7 (beyond the paper): designs for move-and-settle on the study's robot, nominal and robust.
#include <algorithm>
#include <cmath>

#include "../study_steps.hpp"
#include "takt/design/design_run.hpp"
#include "takt/design/population_search.hpp"
#include "takt/profile/trapezoid.hpp"

namespace takt::study {
namespace {

constexpr double kRobustSpread = 0.2;  // ±20 % of each mode's frequency
constexpr int kRobustPoints = 5;
constexpr const char* kSource = "study";  // what a design's errors are prefixed with

// A tuned shaper's name as tables print it.
std::string upper(std::string_view name) {
  std::string out(name);
  std::transform(out.begin(), out.end(), out.begin(), ::toupper);
  return out;
}

// The trapezoid at the slip limits; for a rotation, at the largest α that keeps √(α² + ω⁴) within
// them at the cruise velocity too (the centripetal part is largest there).
MotionLimits trapezoid_at_slip_limits(const MoveStudy& m) {
  const double v = m.move->velocity, a = m.limits.safe.acceleration, d = m.limits.safe.deceleration;
  if (!m.move->rotary()) return {.velocity = v, .acceleration = a, .deceleration = d};
  const double centripetal = v * v * v * v;
  return {.velocity = v,
          .acceleration = std::sqrt(std::max(0.0, a * a - centripetal)),
          .deceleration = std::sqrt(std::max(0.0, d * d - centripetal))};
}

// The hand-built shaped comparators: the trapezoid at the slip limits and the study's time-optimal
// comparator, each through every tuned shaper at the first mode's nominal frequency and damping (but
// the study's own shaper on the time-optimal comparator, a candidate already).
void add_shaped_comparators(const StudySpec& spec, MoveStudy& m) {
  const StudyMove& move = *m.move;
  const MotionLimits limits = trapezoid_at_slip_limits(m);
  const std::vector<std::pair<std::string, Profile>> bases = {
      {"trapezoid", Profile(ProfileKind::kTrapezoid, trapezoid_profile(move.distance, limits))},
      {"time-optimal", find(m, {Role::kTimeOptimal})->profile}};
  const ArmMode& mode = m.robot.modes.front();
  for (const auto& [name, base] : bases) {
    const auto shared = std::make_shared<const Profile>(base);
    for (const auto& kind : kTunedShaperKinds) {
      if (name == "time-optimal" && kind.value == spec.shaper) continue;
      const InputShaper shaper{.kind = kind.value, .frequency = mode.frequency, .damping = mode.damping};
      m.shaped.push_back(
          {name + " + " + upper(kind.name), Origin::kComparator, Profile(ShapedProfile(shared, shaper))});
    }
  }
}

}  // namespace

void add_shaped_settle_designs(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  const StudyMove& move = *m.move;
  add_shaped_comparators(spec, m);
  DesignSpec d;
  d.limits = design_limits(move, m.limits.safe);
  d.accel = default_ramp_bounds(move.degrees.front());
  d.optimizer = spec.optimizer;
  d.objective = DesignSpec::Objective::kMoveAndSettle;
  d.shaper = ShaperFamily::kAny;
  d.profile = DesignSpec::ProfileKind::kTrapezoid;
  // A trapezoid design searches one objective in four populations: a quarter of the generations
  // spends what one of the study's NSGA-II designs does.
  d.optimizer.generations = std::max(1, spec.optimizer.generations / kSearchPopulations);
  progress("design " + move.name + ": a trapezoid through any shaper for move-and-settle");
  m.shaped.push_back(
      {"shaped trapezoid design", Origin::kDesign, run_design(d, m.robot, kSource).best_profile});
  d.profile = DesignSpec::ProfileKind::kTimeOptimal;
  d.optimizer.generations = spec.optimizer.generations;
  d.robust = study_robust_range();
  progress("design " + move.name +
           ": a shaped time-optimal S-curve for the worst move-and-settle over ±20 %");
  m.shaped.push_back(
      {"shaped robust time-optimal design", Origin::kDesign, run_design(d, m.robot, kSource).best_profile});
}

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
