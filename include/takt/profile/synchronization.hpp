#pragma once

#include <optional>

#include "takt/profile/motion_limits.hpp"
#include "takt/profile/profile.hpp"

namespace takt {

/// The same move run k times slower: p(t/k), so velocities scale by 1/k, accelerations by 1/k² and
/// jerks by 1/k³. A Bezier profile keeps its shape (cruise velocity/k, ramp times ·k); a constant-jerk
/// profile keeps its segments, stretched; a shaped profile scales its base and keeps its shaper.
/// Throws InputError when the result leaves the valid ranges.
[[nodiscard]] Profile time_scaled(const Profile& profile, double k);

/// The profile rebuilt to last exactly `duration` [s] ≥ its own (time synchronization, docs/method.md
/// §13). Limit-driven kinds (time-optimal, trapezoid) keep their acceleration and jerk limits in
/// `limits` and get the one velocity limit below their peak that makes the travel time `duration`
/// (the travel time falls strictly as that limit rises, so it is unique). Bezier and S-curve profiles
/// are time-scaled. A shaper keeps its impulse times: the base is resynchronized to
/// `duration` − the shaper's span. Throws InputError when `duration` is shorter than the profile or a
/// limit-driven profile comes without its limits.
[[nodiscard]] Profile with_travel_time(const Profile& profile, const std::optional<MotionLimits>& limits,
                                       double duration);

/// The least whole multiple of `multiple` [s] that is not shorter than `duration` [s] (a duration that
/// is a multiple to rounding stays as it is). Throws InputError unless `multiple` is finite and > 0.
[[nodiscard]] double rounded_up_duration(double duration, double multiple);

/// The profile slowed to the next whole multiple of `multiple` [s], as with_travel_time does, so that
/// a controller with a fixed cycle ends exactly on a tick (the spec key `duration_multiple`).
[[nodiscard]] Profile with_duration_multiple(const Profile& profile,
                                             const std::optional<MotionLimits>& limits, double multiple);

/// A constant-jerk profile with every segment's duration rounded up to a whole multiple of `period`
/// [s], its jerks and accelerations rescaled (one factor for the accel phase, one for the decel
/// phase) so that it still travels its distance rest to rest within its own peaks: every segment end
/// on a controller's tick, where knots make a PVT table exact (docs/export.md). None for another
/// kind, a shaped profile, or a phase whose acceleration would not return to zero.
[[nodiscard]] std::optional<Profile> with_segments_on_ticks(const Profile& profile, double period);

/// Is this a kind the time-optimal or trapezoid builder makes from limits alone?
[[nodiscard]] inline bool limit_driven(ProfileKind kind) {
  return kind == ProfileKind::kTimeOptimal || kind == ProfileKind::kTrapezoid;
}

/// The profile a limit-driven kind makes for a distance under limits.
[[nodiscard]] Profile limit_driven_profile(ProfileKind kind, double distance, const MotionLimits& limits);

}  // namespace takt
