#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "takt/profile/state.hpp"

namespace takt {

class Profile;
class Move;

/// One axis of a knot table: its name ("position" for a profile, "r", "theta", "z" for a move) and
/// the range of velocity and acceleration the exact motion keeps, which the interpolation must keep.
struct KnotLane {
  std::string name;
  double min_velocity = 0.0;
  double max_velocity = 0.0;
  double min_acceleration = 0.0;
  double max_acceleration = 0.0;
  double peak_jerk = 0.0;  ///< max |jerk| [unit/s³]; +∞ where the acceleration steps
};

/// What knots are placed on: the exact state of every lane at any time, the position error the
/// tolerance bounds (for a move, the wafer centre's), and the times where a derivative may jump.
struct KnotSource {
  double duration = 0.0;  ///< [s]
  std::vector<KnotLane> lanes;
  std::vector<double> breakpoints;  ///< interior times, ascending: knots go there when no period is set
  bool acceleration_steps = false;  ///< a PVAT table, one acceleration per knot, cannot follow a step
  std::function<void(double t, std::span<State> out)> exact;
  std::function<double(std::span<const State> exact, std::span<const State> interpolated)> position_error;
};

/// A profile as one lane, its position error the plain difference.
[[nodiscard]] KnotSource knot_source(const Profile& profile);
/// A move's moving axes as lanes (r, theta, z order); the position error is the distance between
/// the exact and the interpolated wafer centre, (r cos θ, r sin θ, z).
[[nodiscard]] KnotSource knot_source(const Move& move);

}  // namespace takt
