#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "takt/choice.hpp"

namespace takt {

/// How the hand is moved (docs/cell-spec.md, "Kinematics"): r and θ as axes of their own (polar),
/// or two coaxial motors through a frog-leg or a SCARA linkage.
enum class KinematicsKind { kPolar, kFrogLeg, kScara };
inline constexpr std::size_t kKinematicsKindCount = 3;
inline constexpr Choices<KinematicsKind, kKinematicsKindCount> kKinematicsKinds{
    {{"polar", KinematicsKind::kPolar},
     {"frog-leg", KinematicsKind::kFrogLeg},
     {"scara", KinematicsKind::kScara}}};

/// The linkage's dimensions. β, the fold, is half the angle between the two upper arms (frog-leg) or
/// half the elbow angle (SCARA): 0 is straight, π/2 folded back onto the shoulder.
struct ArmGeometry {
  double upper_arm = 0.0;   ///< L1 [mm]
  double forearm = 0.0;     ///< L2 [mm]
  double hand = 0.0;        ///< c [mm], from the wrist pivot(s) to the wafer centre
  double pin_offset = 0.0;  ///< e [mm], frog-leg only: each forearm's pin off the hand's axis
  double fold_limit = 0.0;  ///< [rad], the arm never straighter: β ≥ fold_limit
};

/// A quantity and its first three time derivatives: position, velocity, acceleration, jerk.
using Jet = std::array<double, 4>;

/// The two motors' angles (or the hand's r and θ) with their derivatives, at one instant.
struct JointJets {
  Jet first{};   ///< motor 1, or r
  Jet second{};  ///< motor 2, or θ
};

/// A fold with its sine and cosine and the forearm's run along the hand's axis (what the formulas
/// take).
struct FoldAt {
  double beta = 0.0;
  double sin_beta = 0.0;
  double cos_beta = 1.0;
  double forearm_run = 0.0;  ///< [mm]
};

/// A 2 × 2 matrix, row-major: [0][1] is ∂(row 0)/∂(column 1).
using Matrix2 = std::array<std::array<double, 2>, 2>;

/// The map between the two motors (q₁, q₂) and the hand's polar position (r, θ), docs/method.md
/// §19. Both linkages are linear maps of (θ, β) — frog-leg q = (θ + β, θ − β), SCARA q = (θ − β, 2β)
/// — with r = c + L1·cos β + √(L2² − (L1·sin β − e)²), which falls strictly over the workspace
/// β ∈ [least_fold(), π/2). A polar kinematics is the identity, q = (r, θ).
class Kinematics {
 public:
  /// The polar robot: motors are the r and θ axes.
  Kinematics() = default;
  /// Throws InputError naming the field ("kinematics.forearm", …) when the linkage cannot close or
  /// does not fit the kind (SCARA needs L1 = L2 and no pin offset).
  Kinematics(KinematicsKind kind, const ArmGeometry& geometry);

  [[nodiscard]] KinematicsKind kind() const { return kind_; }
  [[nodiscard]] const ArmGeometry& geometry() const { return geometry_; }
  [[nodiscard]] bool polar() const { return kind_ == KinematicsKind::kPolar; }

  /// The straightest fold the arm may take: fold_limit, or past it where r stops growing as the arm
  /// straightens (a pin offset can make it peak before straight).
  [[nodiscard]] double least_fold() const { return least_fold_; }
  /// The largest radius the hand reaches (β = least_fold()) and the least (folded, β → π/2) [mm].
  [[nodiscard]] double reach() const { return reach_; }
  [[nodiscard]] double folded_radius() const { return folded_radius_; }
  /// Is r within the workspace: folded_radius() < r ≤ reach(), and r < reach() where the arm is
  /// singular there (straight, or at a pin offset's peak)? (Polar: every r.)
  [[nodiscard]] bool reaches(double r) const;

  /// r as a function of the fold and its first three derivatives in β: {r, dr/dβ, d²r/dβ², d³r/dβ³}.
  [[nodiscard]] Jet radius_of_fold(double beta) const;
  /// The fold at which the hand is at r (r within the workspace), alone or with its sine and cosine.
  [[nodiscard]] double fold_of_radius(double r) const;
  [[nodiscard]] FoldAt fold_at(double r) const;

  /// (r, θ) of the motor angles (q₁, q₂).
  [[nodiscard]] std::array<double, 2> forward(const std::array<double, 2>& motors) const;
  /// The motor angles (q₁, q₂) that put the hand at (r, θ) (r within the workspace).
  [[nodiscard]] std::array<double, 2> inverse(const std::array<double, 2>& polar) const;
  /// ∂(r, θ)/∂(q₁, q₂) at the motor angles.
  [[nodiscard]] Matrix2 jacobian(const std::array<double, 2>& motors) const;

  /// The hand's (r, θ) jets of the motors' jets: the Jacobian and its time derivatives applied.
  [[nodiscard]] JointJets hand_jets(const JointJets& motors) const;
  /// The motors' jets of the hand's (r, θ) jets: what the motors run for that motion.
  [[nodiscard]] JointJets motor_jets(const JointJets& hand) const;

 private:
  // (θ, β) of the motors and back.
  [[nodiscard]] std::array<double, 2> motors_of(double theta, double beta) const;
  [[nodiscard]] std::array<double, 2> theta_fold_of(const std::array<double, 2>& motors) const;

  KinematicsKind kind_ = KinematicsKind::kPolar;
  ArmGeometry geometry_{};
  double least_fold_ = 0.0;
  double reach_ = 0.0;
  bool singular_reach_ = false;
  double folded_radius_ = 0.0;
};

[[nodiscard]] constexpr std::string_view to_string(KinematicsKind k) {
  return name_of(kKinematicsKinds, k);
}

}  // namespace takt
