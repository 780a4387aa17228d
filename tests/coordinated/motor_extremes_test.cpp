// The motors' exact peaks against a dense bracketed search of the motors' rates, each computed
// pointwise from the hand's state through the kinematics (whose jets tests/kinematics checks
// against central differences); the least fold against the largest r; the reach rule.
#include "takt/coordinated/motor_extremes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "support/dense_search.hpp"
#include "takt/error.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {
// Its own names: the suite is compiled in unity batches beside move_test.cpp.
namespace motor_extremes_test {

constexpr double kPi = std::numbers::pi;
constexpr int kDensePoints = 100000;

const MotionLimits kRadial{800.0, 3000.0, 2500.0, 30000.0, 20000.0};
const MotionLimits kRotary{3.0, 8.0, 7.0, 80.0, 60.0};

Kinematics frog_leg(double pin_offset = 0.0) {
  return Kinematics(
      KinematicsKind::kFrogLeg,
      {.upper_arm = 320.0, .forearm = 320.0, .hand = 100.0, .pin_offset = pin_offset, .fold_limit = 0.1});
}

Kinematics scara() {
  return Kinematics(KinematicsKind::kScara,
                    {.upper_arm = 320.0, .forearm = 320.0, .hand = 100.0, .fold_limit = 0.1});
}

PathSegmentSpec segment(double from, double to, double start_time, const MotionLimits& l) {
  return {to, start_time, Profile(ProfileKind::kTimeOptimal, time_optimal_profile(std::abs(to - from), l)),
          l};
}

// A transfer's shape: retract, a turn that starts while r still moves, an extension overlapping the
// turn's end.
Path overlapped_transfer(double r_far = 660.0) {
  PathSpec spec;
  spec.start[Axis::kR] = r_far;
  spec.axes[Axis::kR].push_back(segment(r_far, 300.0, 0.0, kRadial));
  spec.axes[Axis::kTheta].push_back(segment(0.0, kPi / 2, 0.35, kRotary));
  spec.axes[Axis::kR].push_back(segment(300.0, 600.0, 1.1, kRadial));
  return Path(spec);
}

double motor_rate(const Kinematics& k, const MoveState& s, std::size_t motor, std::size_t rate) {
  const State& r = s.axes[Axis::kR];
  const State& th = s.axes[Axis::kTheta];
  const JointJets q = k.motor_jets({{r.position, r.velocity, r.acceleration, r.jerk},
                                    {th.position, th.velocity, th.acceleration, th.jerk}});
  return (motor == 0 ? q.first : q.second)[rate + 1];
}

void expect_dense_agreement(const Path& path, const Kinematics& k) {
  const MotorExtremes exact = motor_extremes(path, k);
  for (std::size_t m = 0; m < 2; ++m) {
    const MotorPeaks& p = exact.motors[m];
    const double peaks[3] = {p.velocity, p.acceleration, p.jerk};
    for (std::size_t d = 0; d < 3; ++d) {
      const auto size = [&](double t) { return std::abs(motor_rate(k, path.at(t), m, d)); };
      const double dense = test::dense_max(size, 0.0, path.duration(), kDensePoints).value;
      EXPECT_GT(dense, 0.0);
      // Never below what the motion reaches, never above it by more than the stated tolerance.
      EXPECT_LE(dense, peaks[d] * (1.0 + kMotorPeakTolerance)) << "motor " << m + 1 << " rate " << d + 1;
      EXPECT_LE(peaks[d], dense * (1.0 + 1e-9)) << "motor " << m + 1 << " rate " << d + 1;
    }
  }
}

TEST(MotorExtremes, FrogLegPeaksAgreeWithADenseSearch) {
  expect_dense_agreement(overlapped_transfer(), frog_leg());
}

TEST(MotorExtremes, PinOffsetFrogLegAndScaraPeaksAgreeWithADenseSearch) {
  expect_dense_agreement(overlapped_transfer(), frog_leg(30.0));
  expect_dense_agreement(overlapped_transfer(), scara());
}

// The time scale alone, against the dense search's peaks: max over the motors of (v/V, √(a/A), ∛(j/J)),
// whichever rate sets it (limits chosen so that each of the three does once).
TEST(MotorExtremes, TheTimeScaleIsWhatTheDensePeaksAskFor) {
  const Path path = overlapped_transfer();
  const Kinematics k = frog_leg();
  MotorRateLimits peaks{};
  for (std::size_t m = 0; m < 2; ++m) {
    for (std::size_t d = 0; d < 3; ++d) {
      const auto size = [&](double t) { return std::abs(motor_rate(k, path.at(t), m, d)); };
      peaks[m][d] = test::dense_max(size, 0.0, path.duration(), kDensePoints).value;
    }
  }
  for (const MotorRateLimits& limits : {MotorRateLimits{{{0.5, 50.0, 5000.0}, {0.6, 50.0, 5000.0}}},
                                        MotorRateLimits{{{50.0, 0.5, 5000.0}, {50.0, 0.7, 5000.0}}},
                                        MotorRateLimits{{{50.0, 50.0, 0.5}, {50.0, 50.0, 0.9}}}}) {
    double dense = 0.0;
    for (std::size_t m = 0; m < 2; ++m) {
      for (std::size_t d = 0; d < 3; ++d)
        dense = std::max(dense, std::pow(peaks[m][d] / limits[m][d], 1.0 / double(d + 1)));
    }
    const double scale = motor_time_scale(path, k, limits);
    EXPECT_LE(dense, scale * (1.0 + kMotorPeakTolerance));
    EXPECT_LE(scale, dense * (1.0 + 1e-9));
  }
}

TEST(MotorExtremes, PolarMotorsAreTheAxesThemselves) {
  const MotorExtremes e = motor_extremes(overlapped_transfer(), Kinematics());
  EXPECT_NEAR(e.motors[0].velocity, kRadial.velocity, 1e-9);
  EXPECT_NEAR(e.motors[1].velocity, kRotary.velocity, 1e-9);
  EXPECT_NEAR(e.motors[0].acceleration, kRadial.acceleration, 1e-9);
  EXPECT_NEAR(e.motors[1].jerk, kRotary.jerk, 1e-9);
}

TEST(MotorExtremes, TheLeastFoldIsAtTheLargestRadius) {
  const Kinematics k = frog_leg();
  const MotorExtremes e = motor_extremes(overlapped_transfer(700.0), k);
  // e = 0, L1 = L2: r = c + 2L·cos β.
  EXPECT_NEAR(e.min_fold, std::acos((700.0 - 100.0) / 640.0), 1e-12);
}

TEST(MotorExtremes, AMotionBeyondTheReachNamesItsFirstInstant) {
  PathSpec spec;
  spec.start[Axis::kR] = 600.0;
  spec.axes[Axis::kR].push_back(segment(600.0, 760.0, 0.2, kRadial));
  const Path path(spec);
  const Kinematics k = frog_leg();
  try {
    (void)motor_extremes(path, k);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("motion: r leaves the frog-leg arm's reach at t = ", 0), 0u) << what;
    // The instant: where the segment's r passes the reach, found here by bisection on path.at.
    double lo = 0.2, hi = path.duration();
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (path.at(mid).axes[Axis::kR].position <= k.reach() ? lo : hi) = mid;
    }
    const double said = std::stod(what.substr(what.find("t = ") + 4));
    EXPECT_NEAR(said, hi, 1e-8) << what;
  }
}

}  // namespace motor_extremes_test
}  // namespace
}  // namespace takt
