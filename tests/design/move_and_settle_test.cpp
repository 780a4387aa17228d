#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/input_error.hpp"
#include "takt/design/design_run.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/sim/noisy_settling.hpp"
#include "takt/spec/design_file.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt {
namespace {

constexpr const char* kMove = R"(
distance = 680.0
[limits]
velocity = 800.0
motor_time_constant = 0.42
acceleration = 1709.14
[accel]
degree = 5
[optimizer]
objective = "move-and-settle"
population = 48
generations = 60
seed = 3
threads = 2
)";

double best_f1(const DesignRun& run) {
  return run.front.rows.front()[0];
}

TEST(MoveAndSettleDesign, NeverWorseThanThePapersProfilesInTheSameModel) {
  const DesignRun run = run_design(parse_design_spec(kMove, "spec"), default_robot(), "spec");
  ASSERT_EQ(run.front.columns[0], "move_and_settle");
  // The design scores the mean move-and-settle over the laser noise (docs/design-spec.md).
  const SettlingModel model(default_robot());
  const auto mean = [&](const Profile& p) {
    return mean_noisy_move_and_settle(model.predict(p), model.robot());
  };
  double best_paper = INFINITY;
  for (const char* name : {"cubic_linear", "quintic_linear", "quintic_cubic_linear"}) {
    const Profile p = load_profile_spec(std::string(TAKT_EXAMPLES_DIR) + "/" + name + ".toml");
    best_paper = std::min(best_paper, mean(p));
  }
  EXPECT_LE(best_f1(run), best_paper);
  // The front's f1 is the design's move-and-settle, recomputed from its profile.
  EXPECT_NEAR(mean(Profile(run.best_profile)), best_f1(run), 1e-12);
  // And the trapezoid at the slip limit (no settling counted) bounds every design from below.
  EXPECT_GT(best_f1(run), 2 * std::sqrt(680.0 / 1709.14));
}

// The study's linear move on its robot: a cubic ramp whose settling valleys lie a mode's half period
// apart along the ramp time, where SaDE's populations alone ended in the valley 1.8 % above the
// best for seeds 4 and 6 (1.929 s against 1.895 s).
constexpr const char* kCubicValleys = R"(
distance = 680.0
[limits]
velocity = 800.0
motor_time_constant = 0.42
acceleration = 1721.6909984002307
deceleration = 1705.0973855464608
[accel]
degree = 3
[optimizer]
objective = "move-and-settle"
population = 60
generations = 100
threads = 2
)";

TEST(MoveAndSettleDesign, TheShiftedStartsReachTheSameValleyWhateverTheSeed) {
  std::vector<double> best;
  for (const int seed : {1, 4, 6}) {
    const std::string spec = std::string(kCubicValleys) + "seed = " + std::to_string(seed) + "\n";
    best.push_back(best_f1(run_design(parse_design_spec(spec, "spec"), default_robot(), "spec")));
  }
  const auto [least, most] = std::minmax_element(best.begin(), best.end());
  EXPECT_LT(*most / *least - 1.0, 0.005) << best[0] << ", " << best[1] << ", " << best[2];
}

TEST(MoveAndSettleDesign, TheRobustDesignsWorstCaseIsNoWorseThanTheNominalDesigns) {
  const DesignRun nominal = run_design(parse_design_spec(kMove, "spec"), default_robot(), "spec");
  const std::string robust_text =
      std::string(kMove) + "[robust]\nfrequency_range = [0.8, 1.2]\nmode = \"worst\"\npoints = 5\n";
  const DesignRun robust = run_design(parse_design_spec(robust_text, "spec"), default_robot(), "spec");
  ASSERT_EQ(robust.front.columns[0], "worst_move_and_settle");
  const SettlingObjective worst(default_robot(),
                                RobustRange{.frequency_lo = 0.8, .frequency_hi = 1.2, .points = 5},
                                SettlingObjective::Against::kJerk);
  const double nominal_worst = worst.score(Profile(nominal.best_profile)).robust;
  const double robust_worst = worst.score(Profile(robust.best_profile)).robust;
  EXPECT_LE(robust_worst, nominal_worst);
  EXPECT_NEAR(robust_worst, best_f1(robust), 1e-12);
  // The worst case over a range holding the nominal robot is at least the nominal figure.
  const SettlingObjective::Score s = worst.score(Profile(robust.best_profile));
  EXPECT_GE(s.robust, s.nominal - 1e-12);
}

TEST(MoveAndSettleDesign, SensitivityIsTheSettlingModelAtEachFrequency) {
  const DesignRun run = run_design(parse_design_spec(kMove, "spec"), default_robot(), "spec");
  ASSERT_EQ(run.sensitivity.size(), 41u);
  const SensitivityPoint& mid = run.sensitivity[20];
  EXPECT_DOUBLE_EQ(mid.multiple, 1.0);
  EXPECT_DOUBLE_EQ(mid.frequency, default_robot().modes.front().frequency);
  EXPECT_EQ(mid.prediction.settling_time, run.knee_settling.settling_time);
}

TEST(MoveAndSettleDesign, TimeOptimalSCurvesBeatTheTimeOptimalComparatorAndRespectTheSlipLimits) {
  const std::string text = R"(
profile = "time-optimal"
distance = 680.0
[limits]
velocity = 800.0
motor_time_constant = 0.42
acceleration = 1709.14
deceleration = 1689.0
[optimizer]
objective = "move-and-settle"
population = 48
generations = 60
seed = 5
threads = 2
)";
  const DesignRun run = run_design(parse_design_spec(text, "spec"), default_robot(), "spec");
  ASSERT_EQ(run.front.columns[2], "velocity");
  ASSERT_TRUE(run.best_limits);
  const MotionLimits& l = *run.best_limits;
  EXPECT_LE(l.velocity, 800.0);
  EXPECT_LE(l.acceleration, 1709.14);
  EXPECT_LE(l.deceleration, 1689.0);
  const SettlingModel model(default_robot());
  const auto mean = [&](const Profile& p) {
    return mean_noisy_move_and_settle(model.predict(p), model.robot());
  };
  // Never worse than the time-optimal S-curve at the slip limits with a fixed jerk (examples/).
  const Profile comparator = load_profile_spec(std::string(TAKT_EXAMPLES_DIR) + "/time_optimal_linear.toml");
  EXPECT_LE(best_f1(run), mean(comparator));
  EXPECT_NEAR(mean(run.best_profile), best_f1(run), 1e-12);
  EXPECT_GT(best_f1(run), 2 * std::sqrt(680.0 / 1709.14));
}

TEST(MoveAndSettleDesign, SpecKeysAreChecked) {
  const auto error = [](const std::string& text) {
    return test::input_error_of([&] { (void)parse_design_spec(text, "s.toml"); });
  };
  std::string text = kMove;
  EXPECT_NE(
      error(text.replace(text.find("move-and-settle"), 15, "settle")).find("optimizer.objective must be"),
      std::string::npos);
  text = kMove;
  EXPECT_NE(error(text + "[robust]\nfrequency_range = [1.2, 0.8]\n").find("robust.frequency_range"),
            std::string::npos);
  text = kMove;
  text.replace(text.find("objective = \"move-and-settle\""), 29, "objective = \"jerk\"");
  EXPECT_NE(error(text + "[robust]\nmode = \"worst\"\n").find("need optimizer.objective"), std::string::npos);
  text = kMove;
  EXPECT_NE(
      error(text.replace(text.find("threads = 2"), 11, "against = \"robustness\"")).find("needs a [robust]"),
      std::string::npos);
}

}  // namespace
}  // namespace takt
