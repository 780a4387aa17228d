#include "takt/design/move_design.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "move_design_problem.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/design/move_scaling.hpp"
#include "takt/design/population_search.hpp"
#include "takt/error.hpp"
#include "takt/math/bisection.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

// The synchronized baseline: the common factor found to this width, from this least factor.
constexpr double kScaleWidth = 1e-9;
constexpr double kLeastCommonScale = 1e-4;
constexpr int kMaxHalvings = 60;

struct Found {
  std::vector<double> x;
  double travel_time = 0.0;
  long long evaluations = 0;
};

Found evolve(const MoveDesignProblem& problem, const OptimizerOptions& o,
             const std::vector<std::vector<double>>& seeds) {
  const auto [lower, upper] = problem.bounds();
  const SearchProblem search{[&](const std::vector<double>& x) { return problem.travel_time(x); }, lower,
                             upper};
  const SearchResult r = population_search(search, o, seeds);
  return {r.x, r.value, r.evaluations};
}

double distance(const MoveDesignSpec& spec, Axis a) {
  return std::abs(spec.target[a] - spec.start[a]);
}

// One axis alone, the fastest slip-safe time-optimal move within its drive limits.
struct Alone {
  MotionLimits limits;
  double time = 0.0;
};

Alone alone(const MoveDesignSpec& spec, Axis a, const MotionLimits& limits) {
  return {limits, time_optimal_profile(distance(spec, a), limits).duration()};
}

// r alone: the wafer sees |r̈| only, so the slip limit caps the acceleration and deceleration.
Alone radial_alone(const MoveDesignSpec& spec) {
  return alone(spec, Axis::kR, radial_slip_limits(*spec.drive[Axis::kR], spec.wafer));
}

// z alone: no horizontal acceleration; only the downward acceleration is capped, at g/SF.
Alone vertical_alone(const MoveDesignSpec& spec) {
  const bool upward = spec.target[Axis::kZ] > spec.start[Axis::kZ];
  return alone(spec, Axis::kZ, vertical_slip_limits(*spec.drive[Axis::kZ], spec.wafer, upward));
}

// θ alone at a radius: the wafer sees r·√(α² + ω⁴); the fastest such profile is itself a design.
Alone rotary_alone(const MoveDesignSpec& spec, double radius, long long& evaluations) {
  MoveDesignSpec one = spec;
  one.start[Axis::kR] = one.target[Axis::kR] = radius;
  one.target[Axis::kZ] = one.start[Axis::kZ];
  one.drive = {};
  one.drive[Axis::kTheta] = spec.drive[Axis::kTheta];
  const MoveDesignProblem problem(one);
  PerAxis<MotionLimits> full;
  full[Axis::kTheta] = *spec.drive[Axis::kTheta];
  const Found f =
      evolve(problem, spec.optimizer, {problem.variables_of(time_optimal_move(one, full, {}, Sync::kNone))});
  evaluations += f.evaluations;
  const MoveSpec best = problem.candidate(f.x);
  return {*best.axes[Axis::kTheta]->limits, best.axes[Axis::kTheta]->profile.duration()};
}

// The axes one after another: r, and θ before or after it (the faster), then z.
void sequential(const MoveDesignSpec& spec, MoveDesign& out) {
  PerAxis<std::optional<Alone>> axes;
  std::vector<Axis> order;
  if (spec.drive[Axis::kR]) axes[Axis::kR] = radial_alone(spec);
  if (spec.drive[Axis::kTheta]) {
    const Alone first = rotary_alone(spec, spec.start[Axis::kR], out.evaluations);
    const bool r_moves = bool(spec.drive[Axis::kR]);
    const Alone after = r_moves ? rotary_alone(spec, spec.target[Axis::kR], out.evaluations) : first;
    const bool theta_first = first.time <= after.time;
    axes[Axis::kTheta] = theta_first ? first : after;
    order = theta_first ? std::vector{Axis::kTheta, Axis::kR} : std::vector{Axis::kR, Axis::kTheta};
  } else {
    order = {Axis::kR};
  }
  order.push_back(Axis::kZ);
  PerAxis<MotionLimits> limits;
  PerAxis<double> offsets;
  double t = 0.0;
  for (const Axis a : order) {
    if (!axes[a] && a == Axis::kZ && spec.drive[Axis::kZ]) axes[a] = vertical_alone(spec);
    if (!axes[a]) continue;
    limits[a] = axes[a]->limits;
    offsets[a] = t;
    t += axes[a]->time;
  }
  out.sequential = time_optimal_move(spec, limits, offsets, Sync::kNone);
  out.sequential_time = Move(out.sequential).duration();
}

// Sync = time with every drive limit times one factor c, the largest c ≤ 1 that keeps the wafer.
void synchronized(const MoveDesignSpec& spec, MoveDesign& out) {
  const auto move_at = [&](double c) {
    PerAxis<MotionLimits> limits;
    for (const Axis a : kAllAxes) {
      if (const auto& d = spec.drive[a])
        limits[a] = {c * d->velocity, c * d->acceleration, c * d->deceleration, c * d->jerk,
                     c * d->decel_jerk};
    }
    return Move(time_optimal_move(spec, limits, {}, Sync::kTime));
  };
  double c = 1.0;
  if (!slip_safe(move_at(c))) {
    if (!slip_safe(move_at(kLeastCommonScale)))
      throw InputError("wafer: no common share of the drive limits keeps the wafer (tried down to " +
                       format_number(kLeastCommonScale) + ")");
    const auto safe = [&](double share) { return slip_safe(move_at(share)); };
    c = bisect(Bracket{kLeastCommonScale, 1.0}, safe, kMaxHalvings, kScaleWidth).lo;
  }
  out.synchronized_scale = c;
  out.synchronized_time = move_at(c).duration();
}

void validate(const MoveDesignSpec& spec) {
  validate_ends(MoveSpec{spec.start, spec.target, Sync::kNone, spec.wafer, {}});
  bool any = false;
  for (const Axis a : kAllAxes) {
    const bool moves = distance(spec, a) > 0.0;
    if (moves && !spec.drive[a])
      throw InputError(axis_field(a) + ".limits is missing (the axis moves, so it needs its drive limits)");
    any = any || moves;
  }
  if (!any) throw InputError("target: equals start, so there is no move to design");
  spec.optimizer.validate();
}

}  // namespace

MoveDesign design_move(const MoveDesignSpec& given) {
  const auto started = std::chrono::steady_clock::now();
  MoveDesignSpec spec = given;
  validate(spec);
  for (const Axis a : kAllAxes) {
    if (distance(spec, a) == 0.0) spec.drive[a].reset();
  }
  MoveDesign out;
  sequential(spec, out);
  synchronized(spec, out);
  const MoveDesignProblem problem(spec);
  const Found f = evolve(problem, spec.optimizer, {problem.variables_of(out.sequential)});
  out.evaluations += f.evaluations;
  out.best = problem.candidate(f.x);
  out.travel_time = Move(out.best).duration();
  if (!(out.travel_time < out.sequential_time)) {
    out.best = out.sequential;
    out.travel_time = out.sequential_time;
  }
  out.min_slip_margin = wafer_extremes(Move(out.best)).min_margin;
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace takt
