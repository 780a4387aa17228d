// Step 1: the move's limits and robot, the paper's published profiles and the symmetric designs.
#include <algorithm>

#include "../study_steps.hpp"
#include "takt/design/bezier_design.hpp"
#include "takt/design/front_polish.hpp"
#include "takt/metrics/rotary_acceleration.hpp"
#include "takt/profile/bezier_profile.hpp"

namespace takt::study {
namespace {

constexpr double kRotarySampleRate = 100000.0;  // Hz, peak √(α²+ω⁴) of a non-Bezier rotation

MoveLimits move_limits(const StudySpec& spec, const StudyMove& move) {
  const Wafer& w = spec.wafer;
  MoveLimits l;
  const SlipLimits friction = friction_slip_limits(w.friction_coefficient, spec.safety_factor);
  if (move.rotary()) {
    // The paper's rotation: the friction limit at the wafer centre, over the radius (tilt is the
    // linear arm's droop and does not enter).
    l.radius = *move.radius;
    l.design = {friction.acceleration / l.radius, friction.deceleration / l.radius};
    l.safe = l.design;
    const SlipLimits real = friction_slip_limits(w.friction_coefficient, 1.0);
    l.real = {real.acceleration, real.deceleration};
  } else {
    l.design = friction;
    l.real = tilt_slip_limits(w);
    l.safe = tilt_slip_limits(w, spec.safety_factor);
  }
  return l;
}

// The robot as the move sees it. A rotation's tip deflects with the wafer centre's tangential
// acceleration r·α, so the modes' gain (per mm/s²) becomes per rad/s²; its wafer is not simulated
// (its slip is checked on √(α²+ω⁴)·r instead).
RobotModel move_robot(const StudySpec& spec, const StudyMove& move) {
  RobotModel robot = spec.robot;
  if (move.rotary()) {
    for (ArmMode& m : robot.modes) m.gain *= *move.radius;
    robot.wafer.reset();
  } else {
    robot.wafer = spec.wafer;
  }
  return robot;
}

BezierProfile published_profile(double distance, const paper::PublishedProfile& p) {
  std::optional<RampShape> decel;
  if (p.decel_degree) decel = RampShape{p.decel_degree, p.decel_time, p.decel_ratios};
  return BezierProfile(distance, p.velocity, RampShape{p.accel_degree, p.accel_time, p.accel_ratios}, decel);
}

}  // namespace

MoveStudy start_move(const StudySpec& spec, const StudyMove& move) {
  MoveStudy m;
  m.move = &move;
  m.limits = move_limits(spec, move);
  m.robot = move_robot(spec, move);
  m.robot.validate();
  return m;
}

Candidate& add_candidate(MoveStudy& m, std::string name, const CandidateKey& key, Origin origin,
                         Profile profile, std::optional<double> paper_settling) {
  Candidate c{.name = std::move(name), .key = key, .origin = origin, .profile = std::move(profile)};
  c.metrics = compute_metrics(c.profile);
  if (m.move->rotary()) {
    c.peak_slip_acceleration = profile_peak_rotary_acceleration(c.profile, kRotarySampleRate);
    c.slip_factor = m.limits.real.acceleration / (c.peak_slip_acceleration * m.limits.radius);
  } else {
    c.slip_factor = std::min(m.limits.real.acceleration / c.metrics.peak_acceleration,
                             m.limits.real.deceleration / c.metrics.peak_deceleration);
  }
  c.paper_settling = paper_settling;
  m.candidates.push_back(std::move(c));
  return m.candidates.back();
}

DesignLimits design_limits(const StudyMove& move, const SlipLimits& slip) {
  return {move.distance,     move.velocity,     move.motor_time_constant,
          slip.acceleration, slip.deceleration, move.rotary()};
}

void add_designs(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  const StudyMove& move = *m.move;
  if (const auto* profiles = published(move)) {
    for (const auto& p : *profiles) {
      Candidate& c =
          add_candidate(m, std::string(p.name), {Role::kPublished, p.accel_degree, p.decel_degree},
                        Origin::kPaper, Profile(published_profile(move.distance, p)), p.measured_settling);
      c.published = &p;
    }
  }
  for (int degree : move.degrees) {
    progress("design " + move.name + ": " + degree_name(degree) + " Bezier (NSGA-II)");
    const BezierDesignProblem problem(design_limits(move, m.limits.design), default_ramp_bounds(degree),
                                      std::nullopt);
    DesignResult result = with_polished_knee(problem, spec.optimizer, design_nsga2(problem, spec.optimizer));
    add_candidate(m, degree_name(degree) + " design", {Role::kSymmetricDesign, degree}, Origin::kDesign,
                  Profile(problem.profile(result.front[result.knee].x)));
    m.designs.emplace_back(degree, std::move(result));
  }
}

}  // namespace takt::study
