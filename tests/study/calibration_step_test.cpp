// Step 9 on settling times a known robot of the family gives: the global fit finds them again, and
// the ordering search answers the question both ways.
#include <gtest/gtest.h>

#include "study/study_steps.hpp"
#include "takt/sim/settling_model.hpp"
#include "takt/spec/study_file.hpp"

namespace takt::study {
namespace {

Candidate published(const std::string& name, double velocity, RampShape accel) {
  return Candidate{.name = name,
                   .key = {Role::kPublished, accel.degree},
                   .profile = Profile(BezierProfile(680.0, velocity, accel, accel))};
}

// The paper's cubic and quintic Bezier profiles, "measured" on a robot inside the built-in family's box.
struct Table {
  std::vector<Candidate> candidates;
  RobotModel robot;
};

Table synthetic_table(const StudySpec& spec) {
  Table t{{published("cubic", 647.8219, {3, 1.0469, {0.4032}}),
           published("quintic", 748.9721, {5, 0.4554, {0.16, 0.24, 0.44}})},
          spec.robot};
  t.robot.settling.window = 1.5;
  t.robot.servo.position_gain = 40.0;
  t.robot.servo.motor_time_constant = 0.004;
  t.robot.modes[0].damping = 0.06;
  t.robot.modes[0].gain = 0.012;
  const SettlingModel model(t.robot);
  for (Candidate& c : t.candidates) c.paper_settling = model.predict(c.profile).settling_time;
  return t;
}

StudySpec small_spec() {
  StudySpec spec = default_study_spec();
  spec.optimizer.generations = 250;  // the study's default: the step's searches run 30 generations
  return spec;
}

std::vector<FamilyBox> one_mode_box() {
  return {{"servo.position_gain", 10.0, 300.0, true},
          {"servo.motor_time_constant", 0.0005, 0.03, true},
          {"mode.damping", 0.002, 0.2, true},
          {"mode.gain", 1e-4, 2e-2, true}};
}

TEST(CalibrationStep, FitsSettlingTimesOfARobotInTheFamily) {
  const StudySpec spec = small_spec();
  const Table t = synthetic_table(spec);
  ASSERT_TRUE(t.candidates[0].paper_settling && t.candidates[1].paper_settling);
  const std::vector<const Candidate*> profiles = {&t.candidates[0], &t.candidates[1]};
  const FamilyCalibration f = calibrate_family(spec, "one mode", one_mode_box(), profiles, 0, 1);
  // Two settling times, four parameters: the times are met (within the envelope's bias, under half
  // the 12.1 Hz period), though the parameters are not all pinned.
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(f.fit.runs[i].predicted_settling);
    EXPECT_NEAR(*f.fit.runs[i].predicted_settling, *t.candidates[i].paper_settling, 0.5 / 12.1);
  }
  EXPECT_FALSE(f.fit.identifiable);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_GE(f.fit.parameters[i].value, f.box[i].lo);
    EXPECT_LE(f.fit.parameters[i].value, f.box[i].hi);
  }
}

TEST(CalibrationStep, OrderingSearchAnswersBothWays) {
  const StudySpec spec = small_spec();
  const Table t = synthetic_table(spec);
  const std::vector<const Candidate*> profiles = {&t.candidates[0], &t.candidates[1]};
  // On this robot the quintic settles later than the cubic; whether some robot of the family
  // reverses that is the search's question, and the reverse question has the robot itself as a yes.
  ASSERT_GT(*t.candidates[1].paper_settling, *t.candidates[0].paper_settling);
  const FamilyCalibration reversed = calibrate_family(spec, "one mode", one_mode_box(), profiles, 1, 0);
  EXPECT_TRUE(reversed.reproduces);
  EXPECT_LT(reversed.best_gap, 0.0);
  ASSERT_TRUE(reversed.best_settling[1]);
  EXPECT_NEAR(*reversed.best_settling[1], *t.candidates[1].paper_settling, reversed.cubic_tolerance);
  const FamilyCalibration paper = calibrate_family(spec, "one mode", one_mode_box(), profiles, 0, 1);
  EXPECT_FALSE(paper.reproduces);
  EXPECT_GT(paper.best_gap, 0.0);
}

}  // namespace
}  // namespace takt::study
