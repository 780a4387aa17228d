#include "takt/design/shaped_design.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "support/dense_search.hpp"
#include "support/paper_moves.hpp"
#include "takt/design/design_run.hpp"
#include "takt/design/trapezoid_design.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/trapezoid.hpp"
#include "takt/sim/simulation.hpp"
#include "takt/spec/design_file.hpp"

namespace takt {
namespace {

// The built-in robot watched for 3 s, long enough for every profile to settle.
RobotModel robot() {
  RobotModel r = default_robot();
  r.settling.window = 3.0;
  return r;
}

std::string spec_text(const std::string& profile, const std::string& shaper, const std::string& extra = "") {
  return "distance = 680.0\nprofile = \"" + profile +
         "\"\n[limits]\nvelocity = 800.0\nmotor_time_constant = 0.42\nacceleration = 1709.14\n"
         "[optimizer]\nobjective = \"move-and-settle\"\nshaper = \"" +
         shaper + "\"\npopulation = 24\ngenerations = 30\nseed = 2\nthreads = 2\n" + extra;
}

std::shared_ptr<const SettlingObjective> nominal_objective() {
  return std::make_shared<const SettlingObjective>(robot(), std::nullopt, SettlingObjective::Against::kJerk);
}

InputShaper tuned(InputShaper::Kind kind, double frequency, double damping) {
  InputShaper s;
  s.kind = kind;
  s.frequency = frequency;
  s.damping = damping;
  return s;
}

// The trapezoid at the slip limits through `shaper`, built by hand from takt's parts.
Profile hand_built(const InputShaper& shaper) {
  const MotionLimits limits{.velocity = 800.0, .acceleration = 1709.14, .deceleration = 1709.14};
  const auto base =
      std::make_shared<const Profile>(ProfileKind::kTrapezoid, trapezoid_profile(680.0, limits));
  return Profile(ShapedProfile(base, shaper));
}

TEST(ShapedDesignProblem, EncodesAndDecodesEveryShaperItsFamilyHolds) {
  const auto base = std::make_shared<const TrapezoidDesignProblem>(test::kPaperLinearLimits, nullptr);
  const ShaperBox box = shaper_box(robot(), std::nullopt, 3);
  const std::vector<double> at_limits = base->bounds().second;
  const InputShaper zvd = tuned(InputShaper::Kind::kZvd, 12.1, 0.02);
  for (const ShaperFamily family : {ShaperFamily::kZvd, ShaperFamily::kImpulses, ShaperFamily::kAny}) {
    const ShapedDesignProblem p(base, family, box, test::kPaperLinearLimits, nominal_objective());
    const auto x = p.encode(at_limits, zvd);
    ASSERT_TRUE(x) << int(family);
    ASSERT_EQ(x->size(), p.dimension());
    const ShaperImpulses want = shaper_impulses(zvd), got = shaper_impulses(*p.shaper(*x));
    ASSERT_EQ(got.count, want.count);
    for (int i = 0; i < want.count; ++i) {
      EXPECT_NEAR(got.time[size_t(i)], want.time[size_t(i)], 1e-15);
      EXPECT_NEAR(got.amplitude[size_t(i)], want.amplitude[size_t(i)], 1e-15);
    }
  }
  const ShapedDesignProblem zv(base, ShaperFamily::kZv, box, test::kPaperLinearLimits, nominal_objective());
  EXPECT_FALSE(zv.encode(at_limits, zvd));
}

TEST(ShapedDesignProblem, ANegativeImpulseThatOvershootsTheSlipLimitIsInfeasible) {
  const auto base = std::make_shared<const TrapezoidDesignProblem>(test::kPaperLinearLimits, nullptr);
  const ShaperBox box = shaper_box(robot(), std::nullopt, 2);
  const ShapedDesignProblem p(base, ShaperFamily::kImpulses, box, test::kPaperLinearLimits,
                              nominal_objective());
  // Two impulses 1.5, −0.5: the acceleration steps to 1.5 × the limit.
  std::vector<double> x = base->bounds().second;
  x.push_back(0.03);
  x.push_back(-0.5);
  const DesignEvaluation e = p.evaluate(x);
  EXPECT_FALSE(e.feasible());
  EXPECT_NEAR(e.violation, 0.5 + 0.5 + 0.5 * 1709.0 * 0.03 / 800.0, 1e-9);
}

// Family none is the base design itself: the same objectives for every candidate.
TEST(ShapedDesignProblem, FamilyNoneScoresCandidatesAsTheUnshapedDesignDoes) {
  BezierDesignProblem direct(test::kPaperLinearLimits, default_ramp_bounds(5), std::nullopt);
  direct.use_settling_objective(nominal_objective());
  const auto base = std::make_shared<const BezierDesignProblem>(test::kPaperLinearLimits,
                                                                default_ramp_bounds(5), std::nullopt);
  const ShapedDesignProblem none(base, ShaperFamily::kNone, ShaperBox{}, test::kPaperLinearLimits,
                                 nominal_objective());
  ASSERT_EQ(none.dimension(), direct.dimension());
  const auto [lo, hi] = direct.bounds();
  int feasible = 0;
  for (int k = 0; k < 40; ++k) {
    std::vector<double> x(lo.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = lo[i] + (hi[i] - lo[i]) * std::fmod(0.37 * (k + 1) * (i + 1), 1.0);
    const DesignEvaluation a = direct.evaluate(x), b = none.evaluate(x);
    ASSERT_EQ(a.feasible(), b.feasible()) << k;
    if (!a.feasible()) continue;
    ++feasible;
    EXPECT_NEAR(a.objectives[0], b.objectives[0], 1e-12 * a.objectives[0]);
    EXPECT_NEAR(a.objectives[1], b.objectives[1], 1e-9 * a.objectives[1]);
  }
  EXPECT_GT(feasible, 5);
}

// The design can represent the hand-built shaped comparators, which are seeded: it is never worse.
TEST(ShapedDesign, NeverWorseThanEachHandBuiltShapedComparatorInTheSameModel) {
  const DesignRun run = run_design(parse_design_spec(spec_text("trapezoid", "any"), "spec"), robot(), "spec");
  ASSERT_EQ(run.front.rows.size(), 1u);  // a trapezoid without [robust]: one objective
  // Shaped designs score the mean move-and-settle over the laser noise, as every design does.
  const SettlingObjective model(robot(), std::nullopt, SettlingObjective::Against::kJerk);
  const double designed = model.score(run.best_profile).nominal;
  EXPECT_NEAR(designed, run.front.rows.front()[0], 1e-12);
  for (const auto& choice : kTunedShaperKinds) {
    const double comparator = model.score(hand_built(tuned(choice.value, 12.1, 0.02))).nominal;
    EXPECT_LE(designed, comparator) << choice.name;
  }
  // The trapezoid at the slip limits, without settling, bounds every design from below.
  EXPECT_GT(designed, 680.0 / 800.0 + 800.0 / 1709.14);
}

TEST(ShapedDesign, TheDesignsExactPeaksAreADenseSamplingsMaximaWithinTheLimits) {
  const DesignRun run =
      run_design(parse_design_spec(spec_text("time-optimal", "impulses"), "spec"), robot(), "spec");
  ASSERT_TRUE(run.best_profile.shaped());
  const ProfileMetrics m = compute_metrics(run.best_profile);
  const double duration = run.best_profile.duration();
  auto peak = [&](auto f) {
    return test::dense_max([&](double t) { return f(run.best_profile.at(t)); }, 0.0, duration, 200000).value;
  };
  EXPECT_NEAR(m.peak_acceleration, peak([](const State& s) { return s.acceleration; }),
              1e-7 * m.peak_acceleration);
  EXPECT_NEAR(m.peak_deceleration, peak([](const State& s) { return -s.acceleration; }),
              1e-7 * m.peak_deceleration);
  EXPECT_NEAR(m.peak_jerk, peak([](const State& s) { return std::abs(s.jerk); }), 1e-7 * m.peak_jerk);
  EXPECT_NEAR(m.peak_velocity, peak([](const State& s) { return s.velocity; }), 1e-7 * m.peak_velocity);
  // Within the limits to rounding: a weighted mean of the base's values at the limits.
  constexpr double kRounding = 1e-12;
  EXPECT_LE(m.peak_acceleration, 1709.14 * (1 + kRounding));
  EXPECT_LE(m.peak_deceleration, 1709.14 * (1 + kRounding));
  EXPECT_LE(m.peak_velocity, 800.0 * (1 + kRounding));
}

TEST(ShapedDesign, TheRobustDesignsWorstCaseIsNoWorseThanTheNominalDesigns) {
  const std::string range =
      "[robust]\nfrequency_range = [0.8, 1.2]\ndamping_range = [0.01, 0.04]\npoints = 3\ndamping_points = "
      "2\n";
  const DesignRun nominal =
      run_design(parse_design_spec(spec_text("time-optimal", "zv"), "spec"), robot(), "spec");
  const DesignRun robust =
      run_design(parse_design_spec(spec_text("time-optimal", "zv", range), "spec"), robot(), "spec");
  ASSERT_EQ(robust.front.columns[0], "worst_move_and_settle");
  const SettlingObjective worst(robot(),
                                RobustRange{.frequency_lo = 0.8,
                                            .frequency_hi = 1.2,
                                            .damping = std::pair{0.01, 0.04},
                                            .points = 3,
                                            .damping_points = 2},
                                SettlingObjective::Against::kJerk);
  EXPECT_LE(worst.score(robust.best_profile).robust, worst.score(nominal.best_profile).robust);
  EXPECT_NEAR(worst.score(robust.best_profile).robust, robust.front.rows.front()[0], 1e-12);
  // The shaper's frequency stayed within the range.
  const InputShaper& s = robust.best_profile.shaped()->shaper();
  EXPECT_GE(s.frequency, 0.8 * 12.1 * (1 - 1e-12));
  EXPECT_LE(s.frequency, 1.2 * 12.1 * (1 + 1e-12));
  EXPECT_GE(s.damping, 0.01);
  EXPECT_LE(s.damping, 0.04);
}

TEST(ShapedDesign, ASmallRobustBudgetReachesTheNarrowValleyTheDriftSeedsPointTo) {
  // examples/design_shaped_robust.toml at a population of 24 for 30 generations: the worst
  // move-and-settle over the 9 × 4 grid, in takt's simulation with the laser noise, within 1.15 × the
  // lower bound (the trapezoid at the slip limits, no settling).
  const std::string range =
      "[robust]\nfrequency_range = [0.8, 1.2]\ndamping_range = [0.01, 0.04]\npoints = 9\ndamping_points = "
      "4\n";
  const DesignRun robust =
      run_design(parse_design_spec(spec_text("time-optimal", "any", range), "spec"), robot(), "spec");
  const double lower_bound = 680.0 / 800.0 + 800.0 / 1709.14;
  double worst = 0.0;
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 4; ++j) {
      RobotModel drifted = robot();
      drifted.modes[0].frequency = 12.1 * (0.8 + 0.05 * i);
      drifted.modes[0].damping = 0.01 + 0.01 * j;
      const SimulationResult sim = simulate(robust.best_profile, drifted);
      ASSERT_TRUE(sim.settling_time) << i << ", " << j;
      worst = std::max(worst, sim.travel_time + *sim.settling_time);
    }
  }
  EXPECT_LE(worst, 1.15 * lower_bound);
}

}  // namespace
}  // namespace takt
