#pragma once

#include <array>
#include <cstddef>
#include <limits>

namespace takt::detail {

/// The motion proper (after any brake) seen in the frame where its first jerk is positive: its
/// start's velocity and acceleration, the distance to go and the target's velocity and acceleration.
struct Boundary {
  double v0 = 0.0, a0 = 0.0;  ///< [unit/s], [unit/s²]
  double distance = 0.0;      ///< [unit], any sign
  double vf = 0.0, af = 0.0;  ///< [unit/s], [unit/s²]
};

/// The limits in that frame: the first jerk phase drives the acceleration towards a_up.
struct Bounds {
  double v_up = 0.0, v_low = 0.0;  ///< [unit/s], v_low < 0 < v_up
  double a_up = 0.0, a_low = 0.0;  ///< [unit/s²], a_low < 0 < a_up
  double jerk = 0.0;               ///< [unit/s³], > 0
};

/// Durations [s] of the seven phases of jerk +jerk, 0, −jerk, 0, −jerk, 0, +jerk: a rise to a first
/// acceleration peak and its hold at a_up, the fall through zero with the cruise at v_up between its
/// halves, the hold at a_low, and the rise to the target's acceleration (docs/method.md, "Motion
/// from any state").
using Durations = std::array<double, 7>;

/// The jerk of each of the seven phases, in units of Bounds::jerk.
inline constexpr std::array<double, 7> kPhaseJerkSigns{1.0, 0.0, -1.0, 0.0, -1.0, 0.0, 1.0};

/// The acceleration phase `i` of a candidate starts at exactly, or NaN when it is integrated: the
/// hold at a_up (phase 1), zero at the cruise and after it (phases 3 and 4, when the cruise is there),
/// the hold at a_low (phase 5).
[[nodiscard]] inline double exact_entry_acceleration(const Durations& t, std::size_t i, const Bounds& l) {
  const bool cruise = t[3] > 0.0;
  if (i == 1 && t[1] > 0.0) return l.a_up;
  if ((i == 3 || i == 4) && cruise) return 0.0;
  if (i == 5 && t[5] > 0.0) return l.a_low;
  return std::numeric_limits<double>::quiet_NaN();
}

/// Profiles of this family that solve the boundary conditions for one set of active limits, each
/// exact in its case's equations but not yet checked against the limits.
struct Candidates {
  static constexpr int kCapacity = 16;
  std::array<Durations, kCapacity> list{};
  int count = 0;
  void add(const Durations& d) {
    if (count < kCapacity) list[size_t(count++)] = d;
  }
};

/// The cases solved in closed form: already at the target, a single jerk phase, the cruise at v_up,
/// both acceleration peaks held.
[[nodiscard]] Candidates closed_form_candidates(const Boundary& b, const Bounds& l);
/// The cases whose distance equation is a quartic: the first peak held, the second, neither; only
/// those shorter than `bound` [s] (a candidate already found), as each case's duration grows with
/// its variable.
[[nodiscard]] Candidates quartic_candidates(const Boundary& b, const Bounds& l, double bound);

}  // namespace takt::detail
