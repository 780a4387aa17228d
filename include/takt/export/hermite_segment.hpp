#pragma once

#include <array>

#include "takt/choice.hpp"
#include "takt/profile/state.hpp"

namespace takt {

/// How a controller joins two knots (docs/export.md): the cubic that matches position and velocity
/// at both ends (PVT: Galil PV, PMAC PVT, Elmo, ACS), or the quintic that also matches acceleration
/// (PVAT: Power PMAC, cam tables).
enum class KnotInterpolation { kCubicHermite, kQuinticHermite };

/// The interpolations' names in a knot sidecar's `interpolation` key.
inline constexpr Choices<KnotInterpolation, 2> kKnotInterpolations{
    {{"cubic-hermite", KnotInterpolation::kCubicHermite},
     {"quintic-hermite", KnotInterpolation::kQuinticHermite}}};

/// One segment between two knots: position c0 + c1·τ + … + c5·τ⁵ in the time τ ∈ [0, duration]
/// since the first knot (c4 = c5 = 0 for a cubic).
struct HermiteSegment {
  double duration = 0.0;  ///< [s]
  std::array<double, 6> c{};

  [[nodiscard]] State at(double tau) const {
    const auto& k = c;
    return {k[0] + tau * (k[1] + tau * (k[2] + tau * (k[3] + tau * (k[4] + tau * k[5])))),
            k[1] + tau * (2.0 * k[2] + tau * (3.0 * k[3] + tau * (4.0 * k[4] + tau * 5.0 * k[5]))),
            2.0 * k[2] + tau * (6.0 * k[3] + tau * (12.0 * k[4] + tau * 20.0 * k[5])),
            6.0 * k[3] + tau * (24.0 * k[4] + tau * 60.0 * k[5])};
  }
};

/// The segment the controller runs from knot `from` to knot `to`, `duration` [s] > 0 apart: the cubic
/// uses their positions and velocities, the quintic their accelerations as well.
[[nodiscard]] HermiteSegment hermite_segment(KnotInterpolation interpolation, const State& from,
                                             const State& to, double duration);

/// The least and greatest velocity and acceleration of a segment over its whole duration (found
/// where their derivatives vanish, not sampled), and its greatest |jerk|.
struct SegmentExtremes {
  double min_velocity = 0.0;
  double max_velocity = 0.0;
  double min_acceleration = 0.0;
  double max_acceleration = 0.0;
  double max_abs_jerk = 0.0;
};
[[nodiscard]] SegmentExtremes segment_extremes(const HermiteSegment& segment);

}  // namespace takt
