#pragma once

#include <array>
#include <vector>

#include "takt/design/central_composite.hpp"
#include "takt/profile/bezier_ramp.hpp"

namespace takt {

/// The largest |jerk| of a ramp over the parameter grid u = 0, step, 2·step, …, 1: the paper's
/// response in Table 1 (step 0.01), beside the exact peak.
[[nodiscard]] double grid_peak_jerk(const BezierRamp& ramp, double step = 0.01);

/// One run of the quintic peak-jerk experiment (paper §2.2, docs/method.md §4).
struct JerkExperimentRun {
  std::vector<double> coded;     ///< z1, z2, z3
  std::array<double, 3> ratios;  ///< x3, x4, x5
  double grid_peak_jerk = 0.0;   ///< [unit/s³], u step 0.01
  double exact_peak_jerk = 0.0;  ///< [unit/s³]
};

/// The paper's coding: x3 = 0.30 + 0.10·z1, x4 = 0.45 + 0.15·z2, x5 = 0.30 + 0.10·z3.
/// The ramp the paper's experiment ran: x1 = 1 s, x2 = 650 mm/s (§2.2).
inline constexpr double kPaperExperimentRampTime = 1.0;    ///< [s]
inline constexpr double kPaperExperimentVelocity = 650.0;  ///< [mm/s]

inline const std::array<CodedFactor, 3> kPaperQuinticFactors = {{{0.30, 0.10}, {0.45, 0.15}, {0.30, 0.10}}};

/// Runs the central composite design on a quintic ramp of time x1 [s] and velocity x2 [unit/s]
/// (the paper: x1 = 1 s, x2 = 650 mm/s, so x2/x1² = 650).
[[nodiscard]] std::vector<JerkExperimentRun> quintic_jerk_experiment(
    const CentralCompositeDesign& design = {},
    const std::array<CodedFactor, 3>& factors = kPaperQuinticFactors, double x1 = kPaperExperimentRampTime,
    double x2 = kPaperExperimentVelocity);

}  // namespace takt
