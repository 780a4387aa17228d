#include "fit_statistics.hpp"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>

namespace takt::calibration {
namespace {

constexpr double kConfidence = 0.95;
// A parameter takes part in a direction when its share of the unit eigenvector's length² exceeds this.
constexpr double kDirectionShare = 0.01;
// A column of J whose effect, per relative change of its parameter, is below this share of the
// strongest column's is one the residuals do not depend on: above the rounding of a finite
// difference, far below any two channels' weights apart.
constexpr double kNegligibleColumn = 1e-8;

double two_sided_quantile(long long dof) {
  const double p = 0.5 + 0.5 * kConfidence;
  if (dof < 1) return boost::math::quantile(boost::math::normal(), p);
  return boost::math::quantile(boost::math::students_t(double(dof)), p);
}

// Each column to unit length; 0 for a column the residuals barely depend on (relative to the
// parameter's magnitude, against the strongest), which leaves that parameter a null direction.
Eigen::VectorXd column_scale(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& magnitude) {
  const Eigen::VectorXd length = jacobian.colwise().norm().transpose();
  const double strongest = length.cwiseProduct(magnitude).maxCoeff();
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(length.size());
  for (Eigen::Index i = 0; i < length.size(); ++i) {
    if (length(i) * magnitude(i) > kNegligibleColumn * strongest) scale(i) = 1.0 / length(i);
  }
  return scale;
}

}  // namespace

FitStatistics fit_statistics(const Eigen::MatrixXd& jacobian, double ssr, const Eigen::VectorXd& magnitude) {
  const Eigen::Index n = jacobian.rows();
  const Eigen::Index p = jacobian.cols();
  FitStatistics out;
  out.std_error.assign(std::size_t(p), std::nullopt);
  out.identifiable.assign(std::size_t(p), true);
  out.t_quantile = two_sided_quantile(n - p);
  const Eigen::VectorXd scale = column_scale(jacobian, magnitude);
  const Eigen::MatrixXd scaled = jacobian * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled.transpose() * scaled);
  const Eigen::VectorXd lambda = eigen.eigenvalues();  // increasing
  const double largest = lambda(p - 1);
  out.reciprocal_condition = largest > 0.0 ? std::max(0.0, lambda(0)) / largest : 0.0;
  Eigen::MatrixXd inverse = Eigen::MatrixXd::Zero(p, p);
  for (Eigen::Index k = 0; k < p; ++k) {
    const Eigen::VectorXd v = eigen.eigenvectors().col(k);
    if (largest > 0.0 && lambda(k) > kIdentifiableCondition * largest) {
      inverse += v * v.transpose() / lambda(k);
      continue;
    }
    for (Eigen::Index i = 0; i < p; ++i) {
      if (v(i) * v(i) > kDirectionShare) out.identifiable[std::size_t(i)] = false;
    }
  }
  const double s2 = n > p ? ssr / double(n - p) : 1.0;
  for (Eigen::Index i = 0; i < p; ++i) {
    if (!out.identifiable[std::size_t(i)]) continue;
    out.std_error[std::size_t(i)] = std::sqrt(s2 * inverse(i, i)) * scale(i);
  }
  return out;
}

}  // namespace takt::calibration
