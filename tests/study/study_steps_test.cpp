// The study's steps one by one on a small study: each computes into the MoveStudy model what the
// report's sections then read, checked against what the step's inputs imply.
#include "study/study_steps.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "study/study_sections.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/profile/bezier_profile.hpp"
#include "takt/profile/shaped_profile.hpp"
#include "takt/profile/trapezoid.hpp"
#include "takt/spec/study_file.hpp"

namespace takt::study {
namespace {

using ::testing::HasSubstr;

// The built-in study made small: few generations, a slow servo rate, two noisy repeats, two ILC
// iterations; its moves are still the paper's.
StudySpec small_study() {
  StudySpec spec = default_study_spec();
  spec.optimizer.population = 16;
  spec.optimizer.generations = 8;
  spec.robot.rate = 2000.0;
  spec.robot.settling.repeats = 2;
  spec.ilc.iterations = 2;
  return spec;
}

const StudyMove& move_named(const StudySpec& spec, const std::string& name) {
  for (const auto& m : spec.moves) {
    if (m.name == name) return m;
  }
  throw std::logic_error("no move " + name);
}

const StudyProgress kQuiet = [](const std::string&) {};

TEST(StudySteps, StartMoveSetsTheSlipLimitsAndTheRobotTheMoveSees) {
  const StudySpec spec = small_study();
  const MoveStudy linear = start_move(spec, move_named(spec, "linear"));
  const SlipLimits real = tilt_slip_limits(spec.wafer);
  EXPECT_EQ(linear.limits.real.acceleration, real.acceleration);
  EXPECT_DOUBLE_EQ(linear.limits.safe.deceleration, real.deceleration / spec.safety_factor);
  EXPECT_DOUBLE_EQ(linear.limits.design.acceleration, 0.21 * kStandardGravityMm / spec.safety_factor);
  ASSERT_TRUE(linear.robot.wafer.has_value());  // the linear move carries the study's wafer
  const StudyMove& rotation = move_named(spec, "rotation");
  const MoveStudy rotary = start_move(spec, rotation);
  const double r = *rotation.radius;
  EXPECT_DOUBLE_EQ(rotary.limits.design.acceleration, linear.limits.design.acceleration / r);
  EXPECT_DOUBLE_EQ(rotary.robot.modes.front().gain, spec.robot.modes.front().gain * r);
  EXPECT_FALSE(rotary.robot.wafer.has_value());
}

TEST(StudySteps, DesignsAddThePapersProfilesAndOneKneePerDegree) {
  const StudySpec spec = small_study();
  const StudyMove& move = move_named(spec, "linear");
  MoveStudy m = start_move(spec, move);
  add_designs(spec, m, kQuiet);
  ASSERT_NE(find(m, {Role::kPublished, 5, 3}), nullptr);  // Table 9's quintic–cubic
  EXPECT_EQ(find(m, {Role::kPublished, 5, 3})->published->printed_travel_time, 1.5291);
  EXPECT_EQ(find(m, {Role::kPublished, 3})->origin, Origin::kPaper);
  EXPECT_EQ(m.designs.size(), move.degrees.size());
  for (int degree : move.degrees) {
    const Candidate* knee = find(m, {Role::kSymmetricDesign, degree});
    ASSERT_NE(knee, nullptr);
    EXPECT_EQ(knee->profile.bezier()->accel().degree(), degree);
    // Designed under Eq 6's limit, so it keeps at least the safety factor against it.
    EXPECT_LE(knee->metrics.peak_acceleration, m.limits.design.acceleration * (1 + 1e-9));
  }
}

TEST(StudySteps, ComparatorsMatchTheirBaseAndTheShaperDelaysTheTimeOptimal) {
  const StudySpec spec = small_study();
  const StudyMove& move = move_named(spec, "linear");
  MoveStudy m = start_move(spec, move);
  add_designs(spec, m, kQuiet);
  add_comparators(spec, m, kQuiet);
  for (int degree : move.degrees) {
    const Candidate* base = find(m, {Role::kPublished, degree});
    const Candidate* s = find(m, {Role::kMatchedSCurve, degree});
    ASSERT_NE(s, nullptr);
    EXPECT_NEAR(s->metrics.travel_time, base->metrics.travel_time, 1e-12);
    EXPECT_NEAR(s->metrics.peak_velocity, base->metrics.peak_velocity, 1e-9);
  }
  EXPECT_EQ(find(m, {Role::kMatchedSCurve, 3})->paper_settling, paper::kScurveCubicSettling);
  const Candidate* optimal = find(m, {Role::kTimeOptimal});
  const Candidate* shaped = find(m, {Role::kShapedTimeOptimal});
  EXPECT_NEAR(optimal->metrics.peak_jerk,
              find(m, {Role::kSymmetricDesign, move.degrees.front()})->metrics.peak_jerk,
              1e-9 * optimal->metrics.peak_jerk);
  ASSERT_TRUE(shaped->profile.shaped());
  EXPECT_GT(shaped->metrics.travel_time, optimal->metrics.travel_time);
  EXPECT_LE(shaped->metrics.peak_acceleration, optimal->metrics.peak_acceleration * (1 + 1e-12));
}

TEST(StudySteps, AsymmetricDesignsKeepTheTiltThresholdsBothWays) {
  const StudySpec spec = small_study();
  const StudyMove& move = move_named(spec, "linear");
  ASSERT_TRUE(move.asymmetric.has_value());
  const auto [accel_degree, decel_degree] = *move.asymmetric;
  MoveStudy m = start_move(spec, move);
  add_asymmetric_designs(spec, m, kQuiet);
  ASSERT_EQ(m.asymmetric_fronts.size(), 1u);
  for (const Role role : {Role::kAsymmetricPaperMethod, Role::kAsymmetricJoint}) {
    const Candidate* c = find(m, {role, accel_degree, decel_degree});
    ASSERT_NE(c, nullptr);
    const BezierProfile& b = *c->profile.bezier();
    EXPECT_EQ(b.accel().degree(), accel_degree);
    EXPECT_EQ(b.decel().degree(), decel_degree);
    EXPECT_LE(c->metrics.peak_acceleration, m.limits.safe.acceleration * (1 + 1e-9));
    EXPECT_LE(c->metrics.peak_deceleration, m.limits.safe.deceleration * (1 + 1e-9));
  }
}

// A candidate with the figures the verdicts read, and nothing else.
Candidate judged(const std::string& name, double slip_factor, std::optional<double> settling,
                 double slip = 0.0) {
  Candidate c{.name = name,
              .key = {Role::kTimeOptimal},
              .profile = Profile(
                  ProfileKind::kTrapezoid,
                  trapezoid_profile(1.0, {.velocity = 2.0, .acceleration = 4.0, .deceleration = 4.0}))};
  c.slip_factor = slip_factor;
  c.sim.travel_time = 1.0;
  c.sim.settling_time = settling;
  c.sim.wafer_slip = slip;
  return c;
}

TEST(StudySteps, RecommendPicksTheShortestMoveAndSettleThatQualifies) {
  const StudySpec spec = small_study();
  MoveStudy m{.move = &spec.moves.front()};
  m.candidates = {judged("thin margin", 1.1, 0.01), judged("slips", 1.3, 0.01, 0.5),
                  judged("restless", 1.3, std::nullopt), judged("slow", 1.3, 0.30),
                  judged("quick", 1.25, 0.05)};
  recommend(spec, m);
  ASSERT_EQ(m.recommended, std::optional<std::size_t>(4));
  EXPECT_EQ(m.candidates[0].verdict.kind, Verdict::Kind::kSlipMargin);
  EXPECT_EQ(verdict_text(m.candidates[0].verdict), "slip factor 1.1 < 1.2");
  EXPECT_EQ(verdict_text(m.candidates[1].verdict), "the simulated wafer slips 0.5 mm");
  EXPECT_EQ(m.candidates[2].verdict.kind, Verdict::Kind::kNotSettled);
  EXPECT_EQ(m.candidates[3].verdict.kind, Verdict::Kind::kEligible);
  EXPECT_EQ(verdict_text(m.candidates[4].verdict), "recommended");
  // The summary says why: the lead over the runner-up and what ruled the others out.
  const ReportSection summary = summary_section(spec, {m});
  std::string text;
  for (const auto& p : summary.paragraphs) text += p;
  EXPECT_THAT(text, HasSubstr("quick settles in 50 ms and finishes 0.25 s before the runner-up, slow"));
  EXPECT_THAT(text, HasSubstr("2 of 5 profiles qualify"));
  EXPECT_THAT(text, HasSubstr("slip margin under the safety factor: thin margin"));
  EXPECT_THAT(text, HasSubstr("the wafer slips: slips"));
  EXPECT_THAT(text, HasSubstr("not settled in the window: restless"));
}

TEST(StudySteps, RecommendBreaksATieWithinHalfAPercentByTheSmootherProfile) {
  const StudySpec spec = small_study();
  MoveStudy m{.move = &spec.moves.front()};
  const auto with_jerk = [](Candidate c, double peak_jerk) {
    c.metrics.peak_jerk = peak_jerk;
    return c;
  };
  // 1.050 s, 1.054 s (0.38 % slower: tied) and 1.060 s (0.95 % slower: not).
  m.candidates = {with_jerk(judged("fast", 1.3, 0.050), 9000.0),
                  with_jerk(judged("smooth", 1.3, 0.054), 5000.0),
                  with_jerk(judged("smoothest", 1.3, 0.060), 1000.0)};
  recommend(spec, m);
  EXPECT_EQ(m.recommended, std::optional<std::size_t>(1));
  // Equally smooth: the faster.
  m.candidates = {with_jerk(judged("a", 1.3, 0.054), 5000.0), with_jerk(judged("b", 1.3, 0.050), 5000.0)};
  m.recommended.reset();
  recommend(spec, m);
  EXPECT_EQ(m.recommended, std::optional<std::size_t>(1));
}

// The study's settle designs at the reduced study's budget (24 × 30), seeds 1, 2 and 3: each design's
// figure in its own model within 0.5 % of the best of the three (docs/design-spec.md, "Move-and-settle
// objective").
TEST(StudySteps, SettleDesignsGiveTheSameFigureWhateverTheSeed) {
  StudySpec spec = default_study_spec();
  spec.optimizer.population = 24;
  spec.optimizer.generations = 30;
  for (const StudyMove& move : spec.moves) {
    SCOPED_TRACE(move.name);
    std::map<std::string, std::vector<double>> figures;
    for (const unsigned seed : {1u, 2u, 3u}) {
      spec.optimizer.seed = seed;
      MoveStudy m = start_move(spec, move);
      add_settle_designs(spec, m, kQuiet);
      const SettlingObjective nominal(m.robot, std::nullopt, SettlingObjective::Against::kJerk);
      const SettlingObjective robust(m.robot, study_robust_range(), SettlingObjective::Against::kJerk);
      for (const Role role :
           {Role::kSettleDesign, Role::kRobustSettleDesign, Role::kTimeOptimalSettleDesign}) {
        const Candidate* c = nullptr;
        for (const Candidate& k : m.candidates)
          if (k.key.role == role) c = &k;
        ASSERT_NE(c, nullptr);
        const SettlingObjective& scored = role == Role::kRobustSettleDesign ? robust : nominal;
        figures[c->name].push_back(scored.score(c->profile).robust);
      }
    }
    for (const auto& [name, values] : figures) {
      const auto [least, most] = std::minmax_element(values.begin(), values.end());
      EXPECT_LE(*most, 1.005 * *least) << name << ": " << values[0] << ", " << values[1] << ", " << values[2];
    }
  }
}

TEST(StudySteps, SimulationAndLearningFillEveryCandidateAndThePapersBezierProfiles) {
  const StudySpec spec = small_study();
  MoveStudy m = start_move(spec, move_named(spec, "linear"));
  add_designs(spec, m, kQuiet);
  simulate_candidates(m, kQuiet);
  for (const Candidate& c : m.candidates) {
    EXPECT_EQ(c.sim.travel_time, c.profile.duration());
    EXPECT_EQ(c.sim.repeats, spec.robot.settling.repeats);
    EXPECT_FALSE(c.residual_spectrum.frequency.empty());
    EXPECT_GE(c.residual_wide, c.residual_narrow);  // the narrow band lies inside the wide one
  }
  learn(spec, m, kQuiet);
  ASSERT_EQ(m.learning.size(), 3u);  // the paper's cubic, quintic and quintic–cubic
  for (const LearningRun& l : m.learning) {
    EXPECT_EQ(m.candidates[l.candidate].origin, Origin::kPaper);
    EXPECT_EQ(l.run.iterations.size(), std::size_t(spec.ilc.iterations) + 1);  // iteration 0 is the plain run
  }
}

TEST(StudySteps, SettleDesignsKeepTheSlipLimitsAndTheRobustOneCopesWithTheDrift) {
  const StudySpec spec = small_study();
  MoveStudy m = start_move(spec, move_named(spec, "linear"));
  add_settle_designs(spec, m, kQuiet);
  const int degree = m.move->degrees.front();
  const Candidate* nominal = find(m, {Role::kSettleDesign, degree});
  const Candidate* robust = find(m, {Role::kRobustSettleDesign, degree});
  const Candidate* optimal = find(m, {Role::kTimeOptimalSettleDesign});
  ASSERT_TRUE(nominal && robust && optimal);
  for (const Candidate* c : {nominal, robust, optimal}) {
    EXPECT_EQ(c->origin, Origin::kDesign);
    EXPECT_GE(c->slip_factor, spec.safety_factor * (1 - 1e-9));  // designed under the limits with SF
  }
  EXPECT_EQ(optimal->profile.kind(), ProfileKind::kTimeOptimal);
  const RobustRange drift = study_robust_range();
  EXPECT_DOUBLE_EQ(drift.frequency_hi - drift.frequency_lo, 0.4);  // ±20 %
}

TEST(StudySteps, ResponseSurfacePoolsTheTwoTermsThePaperDrops) {
  const ResponseSurfaceStudy rsm = run_response_surface(kQuiet);
  EXPECT_EQ(rsm.runs.size(), 20u);
  EXPECT_THAT(rsm.pooled.dropped, ::testing::ElementsAre("z3^2", "z2*z3"));
  EXPECT_NEAR(100 * rsm.full.r2, 94.80, 0.01);  // the paper's Table 2, from the relabelled Table 1
}

TEST(StudySections, HeadingsAreWordsWithTheMovesUnit) {
  ReportTable t{.id = "t", .columns = {"profile", "peak_acceleration", "rms_error", "verdict"}};
  add_headings(t, "rad");
  EXPECT_EQ(t.headings, (std::vector<std::string>{"profile", "peak acceleration [rad/s²]",
                                                  "rms tracking error [rad]", "verdict"}));
}

}  // namespace
}  // namespace takt::study
