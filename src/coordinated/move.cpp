#include "takt/coordinated/move.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "axis_checks.hpp"
#include "state_sync.hpp"
#include "takt/error.hpp"
#include "takt/profile/synchronization.hpp"

namespace takt {
namespace {

using axis_checks::kDistanceAgreement;
using axis_checks::require_finite;

void validate_points(const MoveSpec& spec) {
  for (const Axis a : kAllAxes) {
    require_finite("start." + std::string(to_string(a)), spec.start[a]);
    require_finite("target." + std::string(to_string(a)), spec.target[a]);
  }
  // Every profile kind moves monotonically from start to target, so the radius stays between them.
  for (const auto& [point, name] : {std::pair{&spec.start, "start"}, {&spec.target, "target"}}) {
    if ((*point)[Axis::kR] < 0.0)
      throw InputError(std::string(name) + ".r must be >= 0 (a radius from the rotation axis; got " +
                       format_number((*point)[Axis::kR]) + ")");
  }
}

void validate_wafer(const SlipCondition& w) {
  if (!(std::isfinite(w.friction_coefficient) && w.friction_coefficient > 0.0))
    throw InputError("wafer.friction_coefficient must be a finite number > 0 (got " +
                     format_number(w.friction_coefficient) + ")");
  if (!(std::isfinite(w.safety_factor) && w.safety_factor >= 1.0))
    throw InputError("wafer.safety_factor must be a finite number >= 1 (got " +
                     format_number(w.safety_factor) + ")");
  if (!(std::isfinite(w.gravity) && w.gravity > 0.0)) throw InputError("wafer.gravity must be > 0");
}

// Each moving axis' spec: a profile over |Δ|, an offset only where sync = none.
void validate_axes(const MoveSpec& spec) {
  for (const Axis a : kAllAxes) {
    const std::optional<AxisSpec>& axis = spec.axes[a];
    const double delta = std::abs(spec.target[a] - spec.start[a]);
    if (!axis) {
      if (delta > 0.0)
        throw InputError(axis_field(a) +
                         " is missing (the axis moves from start to target, so it needs a profile)");
      continue;
    }
    if (delta == 0.0)
      throw InputError(axis_field(a) + ": the axis stands still (start = target), so it takes no profile");
    if (std::abs(axis->profile.distance() - delta) > kDistanceAgreement * delta)
      throw InputError(axis_field(a) +
                       ": the profile's distance must be |target − start| = " + format_number(delta));
    require_finite(axis_field(a) + ".offset", axis->offset);
    if (axis->offset < 0.0)
      throw InputError(axis_field(a) + ".offset must be >= 0 (got " + format_number(axis->offset) + ")");
    if (axis->offset != 0.0 && spec.sync != Sync::kNone)
      throw InputError(axis_field(a) + ".offset is only for sync = \"none\" (sync is \"" +
                       std::string(name_of(kSyncs, spec.sync)) + "\")");
  }
}

// A move with a moving end: its rates finite, every axis that moves a time-optimal one with its
// limits, offsets only for sync = none.
void validate_moving_ends(const MoveSpec& spec) {
  for (const Axis a : kAllAxes) {
    const std::string name(to_string(a));
    require_finite("start." + name + "_velocity", spec.start_rates.velocity[a]);
    require_finite("start." + name + "_acceleration", spec.start_rates.acceleration[a]);
    require_finite("target." + name + "_velocity", spec.target_rates.velocity[a]);
    require_finite("target." + name + "_acceleration", spec.target_rates.acceleration[a]);
    const bool moves = spec.start[a] != spec.target[a] || spec.start_rates.velocity[a] != 0.0 ||
                       spec.start_rates.acceleration[a] != 0.0 || spec.target_rates.velocity[a] != 0.0 ||
                       spec.target_rates.acceleration[a] != 0.0;
    const std::optional<AxisSpec>& axis = spec.axes[a];
    if (!moves) continue;
    if (!axis)
      throw InputError(axis_field(a) +
                       " is missing (the axis moves, so it needs a time-optimal profile's limits)");
    if (axis->profile.kind() != ProfileKind::kTimeOptimal || !axis->limits)
      throw InputError(axis_field(a) +
                       ".kind: a move from or to a moving state takes time-optimal axes (got " +
                       std::string(to_string(axis->profile.kind())) + ")");
    if (axis->offset != 0.0 && spec.sync != Sync::kNone)
      throw InputError(axis_field(a) + ".offset is only for sync = \"none\"");
  }
}

double direction(const MoveSpec& spec, Axis a) {
  return spec.target[a] >= spec.start[a] ? 1.0 : -1.0;
}

using Axes = PerAxis<std::optional<AxisMotion>>;

// Every axis ends when the slowest does: each is rebuilt for the longest travel time.
void synchronize_time(const MoveSpec& spec, Axes& axes) {
  double slowest = 0.0;
  for (const Axis a : kAllAxes) {
    if (axes[a]) slowest = std::max(slowest, axes[a]->profile.duration());
  }
  if (spec.duration_multiple) slowest = rounded_up_duration(slowest, *spec.duration_multiple);
  for (const Axis a : kAllAxes) {
    if (axes[a]) axes[a]->profile = with_travel_time(axes[a]->profile, spec.axes[a]->limits, slowest);
  }
}

std::optional<InputShaper> shaper_of(const Profile& p) {
  if (const ShapedProfile* s = p.shaped()) return s->shaper();
  return std::nullopt;
}

bool same(const std::optional<InputShaper>& a, const std::optional<InputShaper>& b) {
  if (!a || !b) return !a && !b;
  return a->kind == b->kind && a->frequency == b->frequency && a->damping == b->damping &&
         a->tolerance == b->tolerance;
}

// Phase sync can make one normalized profile only from axes of one limit-driven kind with one shaper.
void require_phase_compatible(const MoveSpec& spec, Axis reference) {
  const Profile& ref = spec.axes[reference]->profile;
  for (const Axis a : kAllAxes) {
    if (!spec.axes[a]) continue;
    const Profile& p = spec.axes[a]->profile;
    if (!limit_driven(p.kind()) || p.kind() != ref.kind())
      throw InputError(
          "sync = \"phase\" needs every moving axis of one limit-driven kind (time-optimal or "
          "trapezoid): " +
          axis_field(reference) + " is " + std::string(to_string(ref.kind())) + ", " + axis_field(a) +
          " is " + std::string(to_string(p.kind())));
    if (!spec.axes[a]->limits)
      throw InputError("sync = \"phase\" needs the limits of " + axis_field(a) + "'s " +
                       std::string(to_string(p.kind())) + " profile");
    if (!same(shaper_of(p), shaper_of(ref)))
      throw InputError("sync = \"phase\" needs the same [shaper] on every moving axis (" + axis_field(a) +
                       " differs from " + axis_field(reference) + ")");
  }
}

// The limits of the path parameter s ∈ [0, D] (D = |Δ| of the reference axis): each axis follows
// Δ/D·s, so each of its limits allows s that limit·D/|Δ|; the tightest axis rules.
MotionLimits path_limits(const MoveSpec& spec, Axis reference) {
  const double d = std::abs(spec.target[reference] - spec.start[reference]);
  constexpr double kNone = std::numeric_limits<double>::infinity();
  MotionLimits l{kNone, kNone, kNone, kNone, kNone};
  for (const Axis a : kAllAxes) {
    if (!spec.axes[a]) continue;
    const MotionLimits& m = *spec.axes[a]->limits;
    const double share = d / std::abs(spec.target[a] - spec.start[a]);
    l.velocity = std::min(l.velocity, m.velocity * share);
    l.acceleration = std::min(l.acceleration, m.acceleration * share);
    l.deceleration = std::min(l.deceleration, m.deceleration * share);
    l.jerk = std::min(l.jerk, m.jerk * share);
    l.decel_jerk = std::min(l.decel_jerk, m.decel_jerk * share);
  }
  return l;
}

// One time-optimal (or trapezoid) s(t) under the tightest scaled limits; each axis at start + Δ/D·s.
void synchronize_phase(const MoveSpec& spec, Axes& axes) {
  const Axis* first =
      std::find_if(kAllAxes.begin(), kAllAxes.end(), [&](Axis a) { return bool(spec.axes[a]); });
  if (first == kAllAxes.end()) return;
  const Axis reference = *first;
  require_phase_compatible(spec, reference);
  const double d = std::abs(spec.target[reference] - spec.start[reference]);
  const Profile& ref = spec.axes[reference]->profile;
  const MotionLimits limits = path_limits(spec, reference);
  Profile s = limit_driven_profile(ref.kind(), d, limits);
  if (const auto shaper = shaper_of(ref))
    s = Profile(ShapedProfile(std::make_shared<const Profile>(s), *shaper));
  if (spec.duration_multiple) s = with_duration_multiple(s, limits, *spec.duration_multiple);
  for (const Axis a : kAllAxes) {
    if (!axes[a]) continue;
    axes[a]->profile = s;
    axes[a]->scale = (spec.target[a] - spec.start[a]) / d;
  }
}

}  // namespace

void validate_ends(const MoveSpec& spec) {
  validate_points(spec);
  validate_wafer(spec.wafer);
}

Move::Move(const MoveSpec& spec)
    : start_(spec.start), target_(spec.target), sync_(spec.sync), wafer_(spec.wafer) {
  validate_ends(spec);
  if (spec.moving_ends()) {
    build_from_states(spec);
    return;
  }
  validate_axes(spec);
  for (const Axis a : kAllAxes) {
    if (const auto& axis = spec.axes[a]) {
      axes_[a] = AxisMotion{axis->profile, spec.start[a], direction(spec, a), axis->offset};
      limits_[a] = axis->limits;
    }
  }
  if (sync_ == Sync::kTime) synchronize_time(spec, axes_);
  if (sync_ == Sync::kPhase) synchronize_phase(spec, axes_);
  if (sync_ == Sync::kNone && spec.duration_multiple) {
    for (const Axis a : kAllAxes) {
      if (axes_[a])
        axes_[a]->profile =
            with_duration_multiple(axes_[a]->profile, spec.axes[a]->limits, *spec.duration_multiple);
    }
  }
  for (const Axis a : kAllAxes) {
    if (const auto& m = axes_[a]) duration_ = std::max(duration_, m->start_time + m->profile.duration());
  }
  lay_out_lanes();
}

// A move from or to a moving state: each moving axis the shortest motion between its boundary
// states within its limits, synchronized from them (docs/method.md §28).
void Move::build_from_states(const MoveSpec& spec) {
  validate_moving_ends(spec);
  PerAxis<State> from, to;
  PerAxis<double> offsets{};
  for (const Axis a : kAllAxes) {
    from[a] = {spec.start[a], spec.start_rates.velocity[a], spec.start_rates.acceleration[a], 0.0};
    to[a] = {spec.target[a], spec.target_rates.velocity[a], spec.target_rates.acceleration[a], 0.0};
    if (spec.axes[a]) {
      limits_[a] = spec.axes[a]->limits;
      offsets[a] = spec.axes[a]->offset;
    }
  }
  const detail::AxisStates states = detail::axis_states(from, to);
  for (const Axis a : kAllAxes) {
    if (!states.moves[a]) limits_[a].reset();
  }
  axes_ = detail::synchronized_motions(states, limits_, sync_, spec.duration_multiple, offsets);
  for (const Axis a : kAllAxes) {
    if (const auto& m = axes_[a]) duration_ = std::max(duration_, m->start_time + m->profile.duration());
  }
  lay_out_lanes();
}

Move::Move(const PolarPoint& start, const PolarPoint& target, Sync sync, const SlipCondition& wafer,
           const PerAxis<std::optional<AxisMotion>>& axes, const DriveLimits& limits)
    : start_(start), target_(target), sync_(sync), wafer_(wafer), axes_(axes), limits_(limits) {
  for (const Axis a : kAllAxes) {
    if (const auto& m = axes_[a]) duration_ = std::max(duration_, m->start_time + m->profile.duration());
  }
  lay_out_lanes();
}

void Move::lay_out_lanes() {
  for (const Axis a : kAllAxes) {
    Lane& lane = lanes_[std::size_t(a)];
    lane.start = start_[a];
    lane.target = target_[a];
    lane.before = {start_[a], 0.0, 0.0, 0.0};
    lane.after = {target_[a], 0.0, 0.0, 0.0};
    const std::optional<AxisMotion>& m = axes_[a];
    if (!m) continue;
    lane.scale = m->scale;
    lane.start_time = m->start_time;
    lane.end_time = m->start_time + m->profile.duration();
    const PiecewiseJerkProfile* p = m->profile.piecewise();
    if (p == nullptr) continue;
    if (p->starts_moving()) {
      const State s = p->at(0.0);
      lane.before = {m->start + m->scale * s.position, m->scale * s.velocity, m->scale * s.acceleration, 0.0};
    }
    if (p->ends_moving()) {
      const State e = p->at(p->duration());
      lane.after = {target_[a], m->scale * e.velocity, m->scale * e.acceleration, 0.0};
    }
    lane.tabulated = true;
    lane.piece_start.fill(std::numeric_limits<double>::infinity());
    std::size_t k = 0;
    for (const auto& piece : p->pieces()) {
      const State& e = piece.entry;
      lane.piece_start[k] = piece.start;
      lane.cubic[k++] = {m->start + m->scale * e.position, m->scale * e.velocity,
                         m->scale * e.acceleration / 2.0, m->scale * e.jerk / 6.0};
    }
  }
}

}  // namespace takt
