#include "takt/kinematics/arm_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "takt/error.hpp"

namespace takt {
namespace {

constexpr double kPi = std::numbers::pi;

ArmGeometry frog_leg_arm(double pin_offset = 0.0) {
  return {.upper_arm = 320.0, .forearm = 320.0, .hand = 100.0, .pin_offset = pin_offset, .fold_limit = 0.1};
}

// The wafer centre of a frog-leg with its upper arm at β from the hand's axis, written out as the
// linkage closes: the forearm (L2) spans the upper arm's end to a pin e off the axis, found by
// bisection on the pin's distance along the axis (the pin outward of the elbow).
double closed_linkage_radius(const ArmGeometry& g, double beta) {
  const double ex = g.upper_arm * std::cos(beta);
  const double ey = g.upper_arm * std::sin(beta);
  const auto gap = [&](double d) { return (d - ex) * (d - ex) + (g.pin_offset - ey) * (g.pin_offset - ey); };
  double lo = ex, hi = ex + g.forearm;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) < g.forearm * g.forearm ? lo : hi) = mid;
  }
  return g.hand + 0.5 * (lo + hi);
}

TEST(Kinematics, PolarIsTheIdentity) {
  const Kinematics k;
  EXPECT_TRUE(k.polar());
  EXPECT_EQ(k.forward({400.0, 1.2})[0], 400.0);
  EXPECT_EQ(k.inverse({400.0, 1.2})[1], 1.2);
  const JointJets j{{400.0, 10.0, -3.0, 7.0}, {1.0, 0.5, 0.2, -0.1}};
  EXPECT_EQ(k.motor_jets(j).first, j.first);
  EXPECT_EQ(k.hand_jets(j).second, j.second);
}

TEST(Kinematics, FrogLegWithoutOffsetIsTheClosedForm) {
  const Kinematics k(KinematicsKind::kFrogLeg, frog_leg_arm());
  for (double beta = 0.1; beta < kPi / 2; beta += 0.01)
    EXPECT_NEAR(k.radius_of_fold(beta)[0], 100.0 + 2.0 * 320.0 * std::cos(beta), 1e-10);
  EXPECT_NEAR(k.reach(), 100.0 + 640.0 * std::cos(0.1), 1e-10);
  EXPECT_NEAR(k.folded_radius(), 100.0, 1e-9);
  // ṙ_max = Ω·√(4L² − (r − c)²) at motor speed Ω, pure extension (both motors at ±Ω).
  const double r = 250.0;
  const JointJets q = k.motor_jets(JointJets{{r, 1.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 0.0}});
  EXPECT_NEAR(std::abs(q.first[1]), 1.0 / std::sqrt(4.0 * 320.0 * 320.0 - 150.0 * 150.0), 1e-15);
}

TEST(Kinematics, FrogLegWithAPinOffsetMatchesTheLinkageClosedNumerically) {
  for (const double e : {10.0, 25.0, 60.0}) {
    const ArmGeometry g = frog_leg_arm(e);
    const Kinematics k(KinematicsKind::kFrogLeg, g);
    for (double beta = k.least_fold(); beta < kPi / 2 - 1e-3; beta += 0.013)
      EXPECT_NEAR(k.radius_of_fold(beta)[0], closed_linkage_radius(g, beta), 1e-9) << e << " " << beta;
  }
}

TEST(Kinematics, APinOffsetThatMakesTheReachPeakBeforeStraightStopsThere) {
  ArmGeometry g = frog_leg_arm(60.0);
  g.fold_limit = 0.0;
  const Kinematics k(KinematicsKind::kFrogLeg, g);
  EXPECT_GT(k.least_fold(), 0.0);
  EXPECT_NEAR(k.radius_of_fold(k.least_fold())[1], 0.0, 1e-9);
  // The peak: no fold gives a longer reach.
  for (double beta = 0.0; beta < kPi / 2; beta += 0.001)
    EXPECT_LE(k.radius_of_fold(beta)[0], k.reach() + 1e-9);
}

TEST(Kinematics, ScaraPositionsAreTheFrogLegMapWithItsMotorsRelabelled) {
  const ArmGeometry g = frog_leg_arm();
  const Kinematics scara(KinematicsKind::kScara, g);
  const Kinematics frog(KinematicsKind::kFrogLeg, g);
  for (double t1 = -2.0; t1 < 2.0; t1 += 0.37) {
    for (double t2 = 0.25; t2 < kPi; t2 += 0.29) {
      const auto a = scara.forward({t1, t2});
      const auto b = frog.forward({t1 + t2, t1});
      EXPECT_NEAR(a[0], b[0], 1e-12);
      EXPECT_NEAR(a[1], b[1], 1e-12);
    }
  }
}

class EveryArm : public testing::TestWithParam<int> {
 protected:
  [[nodiscard]] Kinematics arm() const {
    switch (GetParam()) {
      case 0:
        return Kinematics(KinematicsKind::kFrogLeg, frog_leg_arm());
      case 1:
        return Kinematics(KinematicsKind::kFrogLeg, frog_leg_arm(35.0));
      default:
        return Kinematics(KinematicsKind::kScara, frog_leg_arm());
    }
  }
};

TEST_P(EveryArm, ForwardUndoesInverseOverTheWorkspace) {
  const Kinematics k = arm();
  for (double r = k.folded_radius() + 1.0; r <= k.reach(); r += 3.7) {
    for (double theta = -3.0; theta < 3.0; theta += 0.7) {
      const auto back = k.forward(k.inverse({r, theta}));
      EXPECT_NEAR(back[0], r, 1e-12 * r);
      EXPECT_NEAR(back[1], theta, 1e-12);
    }
  }
}

TEST_P(EveryArm, TheJacobianIsForwardsCentralDifference) {
  const Kinematics k = arm();
  const double h = 1e-6;
  for (const double r : {150.0, 300.0, 500.0, 700.0}) {
    const auto q = k.inverse({r, 0.4});
    const Matrix2 j = k.jacobian(q);
    for (std::size_t col = 0; col < 2; ++col) {
      auto up = q, down = q;
      up[col] += h;
      down[col] -= h;
      const auto fu = k.forward(up), fd = k.forward(down);
      for (std::size_t row = 0; row < 2; ++row)
        EXPECT_NEAR(j[row][col], (fu[row] - fd[row]) / (2 * h), 1e-5 * (1.0 + std::abs(j[row][col])));
    }
  }
}

// Motors on smooth curves; the hand's jets from hand_jets() against central differences in time of
// forward()'s positions, and motor_jets() giving the motors' jets back.
TEST_P(EveryArm, JetsAreTheTimeDerivativesOfThePositions) {
  const Kinematics k = arm();
  const auto home = k.inverse({420.0, 0.3});
  const auto motors_at = [&](double t) {
    return std::array<double, 2>{home[0] + 0.3 * std::sin(2.0 * t) + 0.1 * t,
                                 home[1] + 0.2 * std::sin(3.0 * t + 0.5) - 0.05 * t};
  };
  const auto motors_jets_at = [&](double t) {
    JointJets q;
    q.first = {motors_at(t)[0], 0.6 * std::cos(2 * t) + 0.1, -1.2 * std::sin(2 * t), -2.4 * std::cos(2 * t)};
    q.second = {motors_at(t)[1], 0.6 * std::cos(3 * t + 0.5) - 0.05, -1.8 * std::sin(3 * t + 0.5),
                -5.4 * std::cos(3 * t + 0.5)};
    return q;
  };
  const double h = 1e-3;
  for (double t = 0.0; t < 1.5; t += 0.1) {
    const JointJets hand = k.hand_jets(motors_jets_at(t));
    for (std::size_t axis = 0; axis < 2; ++axis) {
      const auto x = [&](double s) { return k.forward(motors_at(s))[axis]; };
      const Jet& got = axis == 0 ? hand.first : hand.second;
      EXPECT_NEAR(got[0], x(t), 1e-9);
      EXPECT_NEAR(got[1], (x(t + h) - x(t - h)) / (2 * h), 1e-3);
      EXPECT_NEAR(got[2], (x(t + h) - 2 * x(t) + x(t - h)) / (h * h), 1e-2);
      EXPECT_NEAR(got[3], (x(t + 2 * h) - 2 * x(t + h) + 2 * x(t - h) - x(t - 2 * h)) / (2 * h * h * h),
                  5e-1);
    }
    const JointJets back = k.motor_jets(hand);
    for (std::size_t d = 0; d < 4; ++d) {
      EXPECT_NEAR(back.first[d], motors_jets_at(t).first[d], 1e-9);
      EXPECT_NEAR(back.second[d], motors_jets_at(t).second[d], 1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, EveryArm, testing::Values(0, 1, 2));

TEST(Kinematics, APureRotationAndAPureExtensionMoveTheMotorsAsTheLinkageSays) {
  const JointJets rotation{{400.0, 0.0, 0.0, 0.0}, {0.2, 1.5, 3.0, 20.0}};
  const JointJets extension{{400.0, 300.0, 2000.0, 9000.0}, {0.2, 0.0, 0.0, 0.0}};
  const Kinematics frog(KinematicsKind::kFrogLeg, frog_leg_arm());
  const JointJets fr = frog.motor_jets(rotation);
  for (std::size_t d = 1; d < 4; ++d) {
    EXPECT_NEAR(fr.first[d], rotation.second[d], 1e-12);
    EXPECT_NEAR(fr.second[d], rotation.second[d], 1e-12);
  }
  const JointJets fe = frog.motor_jets(extension);
  for (std::size_t d = 1; d < 4; ++d) {
    EXPECT_NE(fe.first[d], 0.0);
    EXPECT_NEAR(fe.first[d], -fe.second[d], 1e-12 * std::abs(fe.first[d]));
  }
  const Kinematics scara(KinematicsKind::kScara, frog_leg_arm());
  const JointJets sr = scara.motor_jets(rotation);
  for (std::size_t d = 1; d < 4; ++d) {
    EXPECT_NEAR(sr.first[d], rotation.second[d], 1e-12);
    EXPECT_EQ(sr.second[d], 0.0);
  }
}

TEST(Kinematics, ALinkageThatCannotBeBuiltNamesItsKey) {
  const auto message = [](KinematicsKind kind, const ArmGeometry& g) {
    try {
      const Kinematics k(kind, g);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ArmGeometry g = frog_leg_arm();
  g.forearm = 340.0;
  EXPECT_EQ(message(KinematicsKind::kScara, g).rfind("kinematics.forearm", 0), 0u);
  EXPECT_EQ(message(KinematicsKind::kFrogLeg, g), "");
  // Shorter than the upper arm: the forearm cannot span it folded.
  g.forearm = 300.0;
  EXPECT_EQ(message(KinematicsKind::kFrogLeg, g).rfind("kinematics.forearm", 0), 0u);
  g = frog_leg_arm(40.0);
  EXPECT_EQ(message(KinematicsKind::kScara, g).rfind("kinematics.pin_offset", 0), 0u);
  g = frog_leg_arm(320.0);  // the pin as far off the axis as the upper arm is long
  EXPECT_EQ(message(KinematicsKind::kFrogLeg, g).rfind("kinematics.pin_offset", 0), 0u);
  g = frog_leg_arm();
  g.forearm = 100.0;
  EXPECT_EQ(message(KinematicsKind::kFrogLeg, g).rfind("kinematics.forearm", 0), 0u);
  g = frog_leg_arm();
  g.fold_limit = 1.6;
  EXPECT_EQ(message(KinematicsKind::kFrogLeg, g).rfind("kinematics.fold_limit", 0), 0u);
  g = frog_leg_arm();
  g.upper_arm = std::nan("");
  EXPECT_EQ(message(KinematicsKind::kFrogLeg, g).rfind("kinematics.upper_arm", 0), 0u);
  g = frog_leg_arm();
  g.hand = -1.0;
  EXPECT_EQ(message(KinematicsKind::kFrogLeg, g).rfind("kinematics.hand", 0), 0u);
}

}  // namespace
}  // namespace takt
