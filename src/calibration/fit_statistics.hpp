#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

namespace takt::calibration {

/// What the Jacobian of the noise-weighted residuals says about the fitted parameters.
struct FitStatistics {
  std::vector<std::optional<double>> std_error;  ///< none for an unidentifiable parameter
  std::vector<bool> identifiable;
  double reciprocal_condition = 0.0;  ///< λmin/λmax of the equilibrated JᵀJ
  double t_quantile = 0.0;            ///< t(0.975, N − p): the 95 % interval's half-width per std error
};

/// The reciprocal condition number below which the equilibrated JᵀJ is singular (docs/calibration.md).
inline constexpr double kIdentifiableCondition = 1e-10;

/// Wald statistics at a least-squares solution: J (N × p) of the weighted residuals, their sum of
/// squares, and each parameter's magnitude. JᵀJ is judged equilibrated, D·JᵀJ·D with D scaling each
/// column of J to unit length, so that its condition measures how nearly two parameters' effects on
/// the residuals coincide, not the parameters' units nor the channels' weights (a nearly noise-free
/// encoder outweighs a laser by orders of magnitude). The covariance is s²·(JᵀJ)⁻¹, s² = SSR/(N − p)
/// (1 when N ≤ p), over the directions the data inform (the pseudo-inverse); a parameter is
/// unidentifiable when it takes part in a direction whose eigenvalue falls below
/// kIdentifiableCondition of the largest, or when the residuals do not depend on it (its column,
/// times its magnitude, negligible against the strongest).
[[nodiscard]] FitStatistics fit_statistics(const Eigen::MatrixXd& jacobian, double ssr,
                                           const Eigen::VectorXd& magnitude);

}  // namespace takt::calibration
