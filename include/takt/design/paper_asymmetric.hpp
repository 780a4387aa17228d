#pragma once

#include <optional>

#include "takt/design/nsga2_design.hpp"

namespace takt {

/// The paper's asymmetric design (§4.2): keep the accel ramp of a symmetric design and take, from
/// the front of a symmetric design of the decel degree run under the deceleration limit, the
/// design with the same cruise velocity as the decel ramp.
struct PaperAsymmetricDesign {
  DesignResult accel_design;    ///< symmetric, accel degree, accel limit both ways
  DesignResult decel_design;    ///< symmetric, decel degree, decel limit both ways
  std::size_t decel_pick = 0;   ///< index into decel_design.front (the design nearest the pick's ramp)
  std::vector<double> x;        ///< the asymmetric design's variables (x1_acc, x2, accel ratios, x1_dec, …)
  DesignEvaluation evaluation;  ///< of x in the asymmetric problem
};

/// Runs both symmetric designs with `options`, the accel design's knee searched further
/// (with_polished_knee()), and combines that knee with the decel-front design at the knee's
/// velocity: the smoothest of those that cruise within 1e-4 of it, searched along the decel front
/// by its slope and joined to it; its ramp runs at the knee's velocity, stretched onto the
/// deceleration limit where needed, and where the two ramps then overrun the distance (a knee
/// without cruise) the velocity falls until they fit. Throws InputError when the result still breaks
/// a limit.
[[nodiscard]] PaperAsymmetricDesign design_paper_asymmetric(const BezierDesignProblem& asymmetric,
                                                            const OptimizerOptions& options,
                                                            const DesignProgress& progress = {});

}  // namespace takt
