// The move design: its best move is feasible by an independent check of its samples, within every
// drive limit, never slower than the axes one after another; its baselines are what they say; the
// same seed gives the same move on any number of threads.
#include "takt/design/move_design.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/input_error.hpp"
#include "support/polar_wafer.hpp"
#include "support/tolerances.hpp"
#include "takt/coordinated/move_metrics.hpp"
#include "takt/design/move_scaling.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/spec/move_design_file.hpp"

namespace takt {
namespace {

constexpr double kDesignSampleRate = 10000.0;  // Hz: the independent check samples at a servo rate
using test::kRoundoff;

MoveDesignSpec retract_and_turn() {
  MoveDesignSpec spec;
  spec.start[Axis::kR] = 660.0;
  spec.target[Axis::kR] = 300.0;
  spec.target[Axis::kTheta] = 3.141592653589793;
  spec.drive[Axis::kR] = MotionLimits{800.0, 3000.0, 3000.0, 30000.0, 30000.0};
  spec.drive[Axis::kTheta] = MotionLimits{4.0, 12.0, 12.0, 100.0, 100.0};
  spec.optimizer.population = 16;
  spec.optimizer.generations = 80;
  return spec;
}

// Every sample's margin from its own axis states: μ(g + z̈)/√((r̈ − rθ̇²)² + (rθ̈ + 2ṙθ̇)²).
double least_sampled_margin(const Move& move) {
  double least = INFINITY;
  const double mu = move.wafer().friction_coefficient;
  for (long long k = 0; double(k) / kDesignSampleRate <= move.duration(); ++k) {
    least = std::min(least,
                     test::margin_from_axes(move.at(double(k) / kDesignSampleRate), mu, kStandardGravityMm));
  }
  return least;
}

void expect_within_drive(const MoveSpec& move, const MoveDesignSpec& spec) {
  for (const Axis a : kAllAxes) {
    if (!move.axes[a]) continue;
    const ProfileMetrics m = compute_metrics(move.axes[a]->profile);
    const MotionLimits& d = *spec.drive[a];
    EXPECT_LE(m.peak_velocity, d.velocity * (1 + kRoundoff)) << to_string(a);
    EXPECT_LE(m.peak_acceleration, d.acceleration * (1 + kRoundoff)) << to_string(a);
    EXPECT_LE(m.peak_deceleration, d.deceleration * (1 + kRoundoff)) << to_string(a);
    EXPECT_LE(m.peak_jerk, std::max(d.jerk, d.decel_jerk) * (1 + kRoundoff)) << to_string(a);
  }
}

TEST(MoveDesign, TheBestMoveIsSlipSafeWithinTheDriveAndBeatsTheSequentialMove) {
  const MoveDesignSpec spec = retract_and_turn();
  const MoveDesign d = design_move(spec);
  const Move best(d.best);
  EXPECT_EQ(best.duration(), d.travel_time);
  EXPECT_LE(d.travel_time, d.sequential_time);
  EXPECT_LT(d.travel_time, 0.85 * d.sequential_time);  // overlapping the axes pays even in a short run
  EXPECT_GE(least_sampled_margin(best), spec.wafer.safety_factor);
  EXPECT_GE(d.min_slip_margin, spec.wafer.safety_factor);
  expect_within_drive(d.best, spec);
  expect_within_drive(d.sequential, spec);
  EXPECT_GE(least_sampled_margin(Move(d.sequential)), spec.wafer.safety_factor);
  EXPECT_GT(d.evaluations, 0);
}

TEST(MoveDesign, BaselinesAreWhatTheySay) {
  const MoveDesignSpec spec = retract_and_turn();
  const MoveDesign d = design_move(spec);
  // Sequential: one axis at a time, each starting where the one before ends.
  const Move seq(d.sequential);
  const AxisMotion* r = seq.axis(Axis::kR);
  const AxisMotion* th = seq.axis(Axis::kTheta);
  const bool theta_first = th->start_time == 0.0;
  const AxisMotion* first = theta_first ? th : r;
  const AxisMotion* second = theta_first ? r : th;
  EXPECT_EQ(second->start_time, first->profile.duration());
  EXPECT_NEAR(d.sequential_time, r->profile.duration() + th->profile.duration(),
              kRoundoff * d.sequential_time);
  // r alone: the time-optimal move at the slip limit is the fastest, and the design's r is it.
  const double slip = spec.wafer.slip_limit();
  const MotionLimits r_alone{800.0, slip, slip, 30000.0, 30000.0};
  EXPECT_NEAR(r->profile.duration(), time_optimal_profile(360.0, r_alone).duration(), 1e-6);
  // Synchronized: at the found share of the drive limits the wafer just holds.
  ASSERT_LT(d.synchronized_scale, 1.0);
  const auto at_share = [&](double c) {
    MoveSpec m{spec.start, spec.target, Sync::kTime, spec.wafer, {}};
    for (const Axis a : {Axis::kR, Axis::kTheta}) {
      const MotionLimits& l = *spec.drive[a];
      const MotionLimits s{c * l.velocity, c * l.acceleration, c * l.deceleration, c * l.jerk,
                           c * l.decel_jerk};
      m.axes[a] = AxisSpec{Profile(ProfileKind::kTimeOptimal,
                                   time_optimal_profile(std::abs(spec.target[a] - spec.start[a]), s)),
                           s, 0.0};
    }
    return Move(m);
  };
  EXPECT_GE(*compute_move_metrics(at_share(d.synchronized_scale)).min_slip_margin, spec.wafer.safety_factor);
  EXPECT_LT(*compute_move_metrics(at_share(d.synchronized_scale * (1 + 1e-6))).min_slip_margin,
            spec.wafer.safety_factor);
  EXPECT_EQ(at_share(d.synchronized_scale).duration(), d.synchronized_time);
}

TEST(MoveDesign, SameSeedSameMoveOnAnyThreads) {
  MoveDesignSpec one = retract_and_turn();
  one.optimizer.generations = 30;
  MoveDesignSpec two = one;
  two.optimizer.threads = 2;
  const MoveDesign a = design_move(one);
  const MoveDesign b = design_move(two);
  EXPECT_EQ(a.travel_time, b.travel_time);
  EXPECT_EQ(a.best.axes[Axis::kR]->limits->velocity, b.best.axes[Axis::kR]->limits->velocity);
  EXPECT_EQ(a.best.axes[Axis::kTheta]->offset, b.best.axes[Axis::kTheta]->offset);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(MoveDesign, TimeScalingKeepsTheMarginAtTheSafetyFactor) {
  // A move run k times slower has margin μ(g·k² + z̈)/|a|: with z still, k = √(SF/margin) brings it to SF.
  MoveSpec spec;
  spec.start[Axis::kR] = 500.0;
  spec.target[Axis::kR] = 500.0;
  spec.target[Axis::kTheta] = 2.0;
  spec.sync = Sync::kNone;
  const MotionLimits l{4.0, 12.0, 12.0, 100.0, 100.0};
  spec.axes[Axis::kTheta] =
      AxisSpec{Profile(ProfileKind::kTimeOptimal, time_optimal_profile(2.0, l)), l, 0.0};
  const double k = slip_scale(Move(spec), 0.0);
  const MotionLimits slower = time_scaled_limits(l, k);
  spec.axes[Axis::kTheta] =
      AxisSpec{Profile(ProfileKind::kTimeOptimal, time_optimal_profile(2.0, slower)), slower, 0.0};
  const Move scaled(spec);
  EXPECT_NEAR(*compute_move_metrics(scaled).min_slip_margin, 1.2, 1e-8);
  EXPECT_TRUE(slip_safe(scaled));
}

TEST(MoveDesign, RefusesWhatItCannotDesign) {
  MoveDesignSpec still = retract_and_turn();
  still.target = still.start;
  test::expect_input_error([&] { (void)design_move(still); }, {"target", "no move to design"});
  MoveDesignSpec missing = retract_and_turn();
  missing.drive[Axis::kTheta].reset();
  test::expect_input_error([&] { (void)design_move(missing); }, {"axis.theta.limits is missing"});
  test::expect_input_error(
      [] {
        (void)parse_move_design_spec(
            "kind = \"move\"\n[start]\nr = 1\n[target]\nr = 2\n[axis.r]\nkind = \"bezier\"\n", "d.toml");
      },
      {"d.toml", "axis.r.kind", "time-optimal"});
  test::expect_input_error(
      [] {
        (void)parse_move_design_spec(
            "kind = \"move\"\n[start]\nr = 1\n[target]\nr = 2\n[axis.r.limits]\nvelocity = 1\nacceleration = "
            "1\n",
            "d.toml");
      },
      {"d.toml", "axis.r.limits.jerk is missing"});
  test::expect_input_error(
      [] {
        (void)parse_move_design_spec(
            "kind = \"move\"\n[start]\nr = 1\n[target]\nr = 2\n[optimizer]\nmutation = 1\n", "d.toml");
      },
      {"optimizer.mutation", "allowed: population, generations, seed, threads"});
}

}  // namespace
}  // namespace takt
