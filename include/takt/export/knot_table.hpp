#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "takt/export/hermite_segment.hpp"
#include "takt/profile/state.hpp"

namespace takt {

class Profile;
class Move;

/// The knots of a trajectory at common times, one lane per axis (docs/export.md): what a PVT or
/// PVAT table holds and what a controller interpolates between.
struct KnotTable {
  KnotInterpolation interpolation = KnotInterpolation::kCubicHermite;
  std::vector<double> times;              ///< t₀ = 0 < t₁ < … < the travel time [s]
  std::vector<std::vector<State>> lanes;  ///< lanes[l][i]: lane l at knot i (absolute positions)

  [[nodiscard]] std::size_t knots() const { return times.size(); }
  /// What the controller runs on lane l from knot i to knot i + 1.
  [[nodiscard]] HermiteSegment segment(std::size_t lane, std::size_t i) const {
    return hermite_segment(interpolation, lanes[lane][i], lanes[lane][i + 1], times[i + 1] - times[i]);
  }
};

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

/// How knots are placed.
struct KnotRequest {
  KnotInterpolation interpolation = KnotInterpolation::kCubicHermite;
  double tolerance = 0.0;              ///< the largest position error [unit]
  std::optional<double> period;        ///< every interval a whole multiple of it [s]; the duration must be
  std::optional<double> max_interval;  ///< the longest interval the controller takes [s]
};

/// The interpolation's errors against the exact motion, from a dense check of every segment.
struct KnotErrors {
  double position = 0.0;                  ///< the source's position error
  std::vector<double> lane_position;      ///< per lane, |Δ position|
  std::vector<double> lane_velocity;      ///< per lane, |Δ velocity|
  std::vector<double> lane_acceleration;  ///< per lane, |Δ acceleration|
};

struct PlacedKnots {
  KnotTable table;
  KnotErrors errors;
};

/// Knots placed greedily, each interval as long as it can be while the controller's interpolation
/// stays within the tolerance in position (checked densely) and within every lane's velocity and
/// acceleration range (found exactly per segment). Throws InputError naming "--tolerance" or
/// "--period" when no interval can keep them.
[[nodiscard]] PlacedKnots place_knots(const KnotSource& source, const KnotRequest& request);

/// The dense check alone, of any table against its source.
[[nodiscard]] KnotErrors knot_errors(const KnotSource& source, const KnotTable& table);

}  // namespace takt
