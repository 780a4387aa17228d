#include "takt/spec/study_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>

#include "support/files.hpp"
#include "support/input_error.hpp"
#include "takt/spec/robot_file.hpp"

namespace takt {
namespace {

TEST(StudySpec, TheBuiltInStudyIsExamplesStudyToml) {
  EXPECT_EQ(default_study_text(), test::text_of(TAKT_EXAMPLES_DIR "/study.toml"));
}

TEST(StudySpec, TheDefaultIsThePapersCase) {
  const StudySpec spec = default_study_spec();
  ASSERT_EQ(spec.moves.size(), 2u);
  const StudyMove& linear = spec.moves[0];
  EXPECT_EQ(linear.name, "linear");
  EXPECT_EQ(linear.distance, 680.0);
  EXPECT_EQ(linear.velocity, 800.0);
  EXPECT_EQ(linear.motor_time_constant, 0.42);
  EXPECT_FALSE(linear.rotary());
  ASSERT_TRUE(linear.asymmetric);
  EXPECT_EQ(*linear.asymmetric, std::pair(5, 3));
  EXPECT_EQ(linear.paper, PaperMove::kLinear);
  const StudyMove& rotation = spec.moves[1];
  EXPECT_EQ(rotation.distance, std::numbers::pi / 2);
  EXPECT_EQ(rotation.radius, 660.0);
  EXPECT_EQ(rotation.paper, PaperMove::kRotation);
  EXPECT_EQ(spec.wafer.friction_coefficient, 0.21);
  EXPECT_EQ(spec.safety_factor, 1.2);
  EXPECT_EQ(spec.wafer.tilt_decel_deg, 0.07433);
  // The study's robot is the built-in robot without its wafer (the study's [wafer] replaces it).
  RobotModel builtin = default_robot();
  builtin.wafer.reset();
  EXPECT_EQ(format_robot_spec(spec.robot), format_robot_spec(builtin));
  EXPECT_FALSE(spec.robot.wafer);
}

TEST(StudySpec, TheEffectiveConfigurationReadsBackAsTheSameStudy) {
  StudySpec spec = default_study_spec();
  spec.wafer.friction_coefficient = 0.1 + 0.2;  // not a short decimal: must round-trip exactly
  spec.moves[0].degrees = {3, 7};
  spec.shaper = InputShaper::Kind::kEi;
  spec.robot.modes.push_back({30.0, 0.05, 0.001});
  const std::string text = format_study_spec(spec);
  const StudySpec back = parse_study_spec(text, "effective");
  EXPECT_EQ(format_study_spec(back), text);
  EXPECT_EQ(back.wafer.friction_coefficient, 0.1 + 0.2);
  EXPECT_EQ(back.moves[0].degrees, (std::vector<int>{3, 7}));
  EXPECT_EQ(back.shaper, InputShaper::Kind::kEi);
  EXPECT_EQ(back.robot.modes.size(), 2u);
}

TEST(StudySpec, ErrorsNameTheSourceAndTheKey) {
  const std::string move =
      "[[move]]\nname = \"m\"\ndistance = 100.0\nvelocity = 500.0\nmotor_time_constant = 0.2\n";
  const auto error = [](const std::string& text) {
    return test::input_error_of([&] { (void)parse_study_spec(text, "s.toml"); });
  };
  EXPECT_EQ(parse_study_spec(move, "s.toml").moves[0].paper, PaperMove::kNone);
  EXPECT_EQ(error(move + "degrees = [3, 6]\n"),
            "s.toml: move[0].degrees must be an odd degree from 3 to 15 (got 6)");
  EXPECT_NE(error(move + "paper = \"linear\"\n").find("move[0].paper = \"linear\" needs the paper's move"),
            std::string::npos);
  EXPECT_NE(error("[wafer]\nmass = 0.0\n" + move).find("s.toml: wafer.mass must be > 0 kg"),
            std::string::npos);
  EXPECT_NE(error(move + "[robot]\nrate = 10000\n[robot.servo]\nkind = \"pid\"\n").find("robot.servo.kind"),
            std::string::npos);
  EXPECT_NE(error("robot_file = \"r.toml\"\n" + move + "[robot]\nrate = 1000\n").find("not both"),
            std::string::npos);
  EXPECT_NE(error(move + "[comparators]\nshaper = 3\n").find("comparators.shaper"), std::string::npos);
  EXPECT_NE(error("title = \"x\"\n").find("move is missing"), std::string::npos);
  // [cell.linkage] takes a frog-leg or SCARA cell only, and its own keys.
  const std::string cell = "[cell]\nroute = [\"foup\", \"aligner\"]\n[cell.linkage]\n";
  EXPECT_NE(error(move + cell + "file = \"" TAKT_EXAMPLES_DIR "/cell.toml\"\n")
                .find("s.toml: cell.linkage.file: must be a frog-leg or SCARA cell"),
            std::string::npos);
  EXPECT_NE(error(move + cell + "threads = 2\n").find("cell.linkage.threads"), std::string::npos);
  EXPECT_NE(error(move + cell + "population = 10\n").find("cell.linkage.population must be a multiple of 4"),
            std::string::npos);
  // [cell.cluster] names its own keys.
  const std::string cluster = "[cell]\nroute = [\"foup\", \"aligner\"]\n[cell.cluster]\n";
  EXPECT_NE(error(move + cluster + "lot = 25\n").find("cell.cluster.lot"), std::string::npos);
  EXPECT_NE(error(move + cluster + "wafers = 0\n").find("cell.cluster.wafers"), std::string::npos);
  EXPECT_NE(error(move + cluster + "file = \"missing.toml\"\n").find("missing.toml"), std::string::npos);
}

TEST(StudySpec, TheBuiltInStudyRunsTheBuiltInClusterToolsLot) {
  const StudySpec spec = default_study_spec();
  ASSERT_TRUE(spec.cell && spec.cell->cluster);
  const StudyCluster& k = *spec.cell->cluster;
  EXPECT_EQ(k.cell.blades.size(), kBlades);
  EXPECT_TRUE(k.file.empty());
  EXPECT_EQ(k.route, (std::vector<std::string>{"foup", "aligner", "etch", "cool", "foup"}));
  EXPECT_EQ(k.wafers, kStudyClusterWafers);
  EXPECT_EQ(k.search.population, kStudyClusterPopulation);
  EXPECT_EQ(k.search.generations, kStudyClusterGenerations);
  const StudySpec back = parse_study_spec(format_study_spec(spec), "effective");
  ASSERT_TRUE(back.cell && back.cell->cluster);
  EXPECT_EQ(back.cell->cluster->route, k.route);
  EXPECT_EQ(back.cell->cluster->wafers, k.wafers);
  EXPECT_EQ(back.cell->cluster->search.generations, k.search.generations);
}

TEST(StudySpec, TheBuiltInStudyRunsItsRouteOnTheBuiltInFrogLegToo) {
  const StudySpec spec = default_study_spec();
  ASSERT_TRUE(spec.cell && spec.cell->linkage);
  const StudyLinkage& l = *spec.cell->linkage;
  EXPECT_EQ(l.cell.kinematics.kind(), KinematicsKind::kFrogLeg);
  EXPECT_TRUE(l.file.empty());
  EXPECT_EQ(l.search.generations, kStudyLinkageGenerations);
  EXPECT_EQ(l.search.seed, spec.cell->search.seed);
  // The effective configuration keeps it.
  const StudySpec back = parse_study_spec(format_study_spec(spec), "effective");
  ASSERT_TRUE(back.cell && back.cell->linkage);
  EXPECT_EQ(back.cell->linkage->search.generations, l.search.generations);
}

}  // namespace
}  // namespace takt
