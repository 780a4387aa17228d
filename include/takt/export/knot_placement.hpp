#pragma once

#include <optional>
#include <vector>

#include "takt/export/knot_source.hpp"
#include "takt/export/knot_table.hpp"

namespace takt {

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
