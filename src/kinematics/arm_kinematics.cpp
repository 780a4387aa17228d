#include "takt/kinematics/arm_kinematics.hpp"

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <exception>
#include <numbers>
#include <string>

#include "takt/error.hpp"
#include "takt/kinematics/linkage_jets.hpp"

namespace takt {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;
// Where a pin offset makes r peak before the arm is straight, that peak is located to rounding.
constexpr int kPeakBits = 52;
constexpr std::uintmax_t kPeakIterations = 200;

std::string field(std::string_view key) {
  return "kinematics." + std::string(key);
}

void require_positive(double value, std::string_view key, std::string_view what) {
  if (!(std::isfinite(value) && value > 0.0))
    throw InputError(field(key) + " must be a number > 0 (" + std::string(what) + ") [mm]");
}

void validate_geometry(KinematicsKind kind, const ArmGeometry& g) {
  require_positive(g.upper_arm, "upper_arm", "L1");
  require_positive(g.forearm, "forearm", "L2");
  if (!(std::isfinite(g.hand) && g.hand >= 0.0))
    throw InputError(field("hand") + " must be a number ≥ 0 (c, wrist pivot to wafer centre) [mm]");
  if (!(std::isfinite(g.pin_offset) && g.pin_offset < g.upper_arm))
    throw InputError(field("pin_offset") +
                     " must be a finite number below upper_arm [mm] (the pin lies within the "
                     "upper arm's reach of the hand's axis)");
  if (!(std::isfinite(g.fold_limit) && g.fold_limit >= 0.0 && g.fold_limit < kHalfPi))
    throw InputError(field("fold_limit") + " must be in [0, π/2) [rad]");
  if (kind == KinematicsKind::kScara) {
    if (g.forearm != g.upper_arm)
      throw InputError(field("forearm") +
                       " must equal upper_arm on a scara arm (its 1 : 2 belt keeps the hand "
                       "radial only with equal links; got " +
                       format_number(g.forearm) + " and " + format_number(g.upper_arm) + ")");
    if (g.pin_offset != 0.0) throw InputError(field("pin_offset") + " is for frog-leg arms only (scara: 0)");
  }
  // The forearm spans the upper arm's end to its pin for every fold: |L1·sin β − e| ≤ L2 over
  // [fold_limit, π/2], where L1·sin β − e is monotone (extremes at the ends; equality only folded).
  const double straightest = g.upper_arm * std::sin(g.fold_limit) - g.pin_offset;
  const double folded = g.upper_arm - g.pin_offset;
  if (!(std::abs(straightest) < g.forearm && std::abs(folded) <= g.forearm))
    throw InputError(field("forearm") + " is too short to close the linkage (it must reach |L1·sin β − e| " +
                     "for every fold; got L2 = " + format_number(g.forearm) + ")");
}

}  // namespace

Kinematics::Kinematics(KinematicsKind kind, const ArmGeometry& geometry) : kind_(kind), geometry_(geometry) {
  if (polar()) return;
  validate_geometry(kind, geometry);
  least_fold_ = geometry.fold_limit;
  if (radius_of_fold(least_fold_)[1] > 0.0) {
    // r grows while the arm straightens down to where the forearm crosses the hand's axis
    // (L1·sin β = e): past the peak between, the arm would fold the other way.
    const double crossing = std::asin(std::clamp(geometry.pin_offset / geometry.upper_arm, 0.0, 1.0));
    const auto slope = [&](double b) { return radius_of_fold(b)[1]; };
    std::uintmax_t iterations = kPeakIterations;
    try {
      const auto [lo, hi] = boost::math::tools::toms748_solve(
          slope, least_fold_, crossing, boost::math::tools::eps_tolerance<double>(kPeakBits), iterations);
      least_fold_ = 0.5 * (lo + hi);
    } catch (const std::exception&) {  // dimensions so far apart that the slope cannot be bracketed
      throw InputError(field("pin_offset") + ": the linkage's reach has no peak to find (got e = " +
                       format_number(geometry.pin_offset) + " mm)");
    }
  }
  reach_ = radius_of_fold(least_fold_)[0];
  singular_reach_ = !(radius_of_fold(least_fold_)[1] < 0.0);
  if (!std::isfinite(reach_))
    throw InputError(field("upper_arm") + ": the linkage's dimensions give no finite reach");
  // Folded (β = π/2): the forearm spans L1 − e across the axis, the rest along it.
  const double across = geometry.upper_arm - geometry.pin_offset;
  folded_radius_ = geometry.hand + std::sqrt(geometry.forearm * geometry.forearm - across * across);
}

bool Kinematics::reaches(double r) const {
  // Where r peaks (dr/dβ = 0: straight without a pin offset, or the offset's peak) the arm is
  // singular, no motor rate moves the hand radially: that radius is outside.
  return polar() || (r > folded_radius_ && (singular_reach_ ? r < reach_ : r <= reach_));
}

Jet Kinematics::radius_of_fold(double beta) const {
  return linkage::radius_of_fold(geometry_, std::sin(beta), std::cos(beta));
}

FoldAt Kinematics::fold_at(double r) const {
  const ArmGeometry& g = geometry_;
  // The pin sits at (r − c, e) in the hand's frame, at ρ from the shoulder and L2 from the upper
  // arm's end: the law of cosines gives the upper arm's angle γ from the pin's direction α, and
  // β = α + γ (the pin outward of the elbow).
  const double d = r - g.hand;
  const double rho = g.pin_offset == 0.0 ? d : std::hypot(d, g.pin_offset);
  const double cos_g = std::clamp(
      (g.upper_arm * g.upper_arm + rho * rho - g.forearm * g.forearm) / (2.0 * g.upper_arm * rho), -1.0, 1.0);
  const double sin_g = std::sqrt(1.0 - cos_g * cos_g);
  const double cos_a = d / rho;
  const double sin_a = g.pin_offset / rho;
  const double sin_b = sin_a * cos_g + cos_a * sin_g;
  const double cos_b = cos_a * cos_g - sin_a * sin_g;
  return {std::atan2(sin_b, cos_b), sin_b, cos_b, d - g.upper_arm * cos_b};
}

double Kinematics::fold_of_radius(double r) const {
  return fold_at(r).beta;
}

std::array<double, 2> Kinematics::motors_of(double theta, double beta) const {
  return linkage::motors_of(kind_, theta, beta);
}

std::array<double, 2> Kinematics::theta_fold_of(const std::array<double, 2>& q) const {
  if (kind_ == KinematicsKind::kScara) return {q[0] + 0.5 * q[1], 0.5 * q[1]};
  return {0.5 * (q[0] + q[1]), 0.5 * (q[0] - q[1])};
}

std::array<double, 2> Kinematics::forward(const std::array<double, 2>& motors) const {
  if (polar()) return motors;
  const auto [theta, beta] = theta_fold_of(motors);
  return {radius_of_fold(beta)[0], theta};
}

std::array<double, 2> Kinematics::inverse(const std::array<double, 2>& polar_position) const {
  if (polar()) return polar_position;
  return motors_of(polar_position[1], fold_of_radius(polar_position[0]));
}

Matrix2 Kinematics::jacobian(const std::array<double, 2>& motors) const {
  if (polar()) return {{{1.0, 0.0}, {0.0, 1.0}}};
  const double dr_dbeta = radius_of_fold(theta_fold_of(motors)[1])[1];
  // ∂(θ, β)/∂q of the linkage's linear map.
  const Matrix2 tb = kind_ == KinematicsKind::kScara ? Matrix2{{{1.0, 0.5}, {0.0, 0.5}}}
                                                     : Matrix2{{{0.5, 0.5}, {0.5, -0.5}}};
  return {{{dr_dbeta * tb[1][0], dr_dbeta * tb[1][1]}, {tb[0][0], tb[0][1]}}};
}

JointJets Kinematics::hand_jets(const JointJets& motors) const {
  if (polar()) return motors;
  Jet theta{}, beta{};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto tb = theta_fold_of({motors.first[k], motors.second[k]});
    theta[k] = tb[0];
    beta[k] = tb[1];
  }
  // k = 1 … 3 of the positions are derivatives, which the linear map carries as it carries angles.
  const Jet f = radius_of_fold(beta[0]);
  const Jet r = {f[0], f[1] * beta[1], f[2] * beta[1] * beta[1] + f[1] * beta[2],
                 f[3] * beta[1] * beta[1] * beta[1] + 3.0 * f[2] * beta[1] * beta[2] + f[1] * beta[3]};
  return {r, theta};
}

JointJets Kinematics::motor_jets(const JointJets& polar_jets) const {
  if (polar()) return polar_jets;
  const Jet& r = polar_jets.first;
  const Jet& theta = polar_jets.second;
  const FoldAt fold = fold_at(r[0]);
  const Jet beta = linkage::fold_jet(
      fold.beta, linkage::radius_of_fold(geometry_, fold.sin_beta, fold.cos_beta, fold.forearm_run), r);
  JointJets q;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto m = motors_of(theta[k], beta[k]);
    q.first[k] = m[0];
    q.second[k] = m[1];
  }
  return q;
}

}  // namespace takt
