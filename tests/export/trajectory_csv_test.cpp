// The export and its check together: what write_trajectory_csv writes, check_trajectory accepts, and
// each kind of damage is refused with the line and the reason.
#include "takt/export/trajectory_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "support/files.hpp"
#include "support/input_error.hpp"
#include "takt/io/sha256.hpp"
#include "takt/io/trajectory_check.hpp"
#include "takt/profile/trapezoid.hpp"

namespace takt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr double kRate = 1000.0;  // Hz

Profile move() {
  return {ProfileKind::kTrapezoid,
          trapezoid_profile(100.0, {.velocity = 200.0, .acceleration = 1000.0, .deceleration = 800.0})};
}

std::string check_error(const std::string& csv, const TrajectoryLimits& limits = {}) {
  std::istringstream in(csv);
  return test::input_error_of([&] { (void)check_trajectory(in, "m.csv", std::nullopt, limits); });
}

class TrajectoryCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_folder("trajectory");
    written_ = write_trajectory_csv(move(), kRate, dir_ / "m.csv");
    text_ = test::text_of(dir_ / "m.csv");
  }
  fs::path dir_;
  TrajectoryExport written_;
  std::string text_;
};

TEST_F(TrajectoryCsv, RowsOnTheGridAndALastRowAtTheTravelTime) {
  const Profile p = move();
  EXPECT_EQ(written_.samples, (long long)std::count(text_.begin(), text_.end(), '\n') - 1);
  EXPECT_GE(written_.samples, (long long)std::floor(p.duration() * kRate) + 1);  // k = 0…⌊T·rate⌋ at least
  EXPECT_EQ(written_.travel_time, p.duration());
  EXPECT_EQ(written_.final_position, p.distance());
  EXPECT_EQ(written_.sha256, sha256_of_file(dir_ / "m.csv"));
  EXPECT_EQ(text_.substr(0, text_.find('\n')), "t,position,velocity,acceleration,jerk");
}

TEST_F(TrajectoryCsv, TheCheckAcceptsTheExportAndReadsItsPeaks) {
  std::istringstream in(text_);
  const TrajectoryCheck c = check_trajectory(in, "m.csv", std::nullopt, {.velocity = 200.0});
  EXPECT_EQ(c.samples, written_.samples);
  EXPECT_EQ(c.final_position, 100.0);
  EXPECT_DOUBLE_EQ(c.peak_velocity, 200.0);
  EXPECT_DOUBLE_EQ(c.peak_acceleration, 1000.0);
  EXPECT_DOUBLE_EQ(c.peak_deceleration, 800.0);
  EXPECT_THAT(c.checks, ::testing::Contains("within the given limits"));
}

TEST_F(TrajectoryCsv, TheCheckRefusesEachDamageWithItsLine) {
  const std::size_t fourth_line = text_.find('\n', text_.find('\n', text_.find('\n') + 1) + 1) + 1;
  EXPECT_THAT(check_error(""), HasSubstr("m.csv:1: empty file"));
  EXPECT_THAT(check_error("t,x\n"), HasSubstr("m.csv:1: header must be"));
  EXPECT_THAT(check_error(text_.substr(0, text_.size() - 1)), HasSubstr("no newline: the file is cut short"));
  EXPECT_THAT(check_error(text_.substr(0, fourth_line)), HasSubstr("m.csv:3: the move must end at rest"));
  std::string nan = text_;
  nan.replace(fourth_line, nan.find(',', fourth_line) - fourth_line, "nan");
  EXPECT_THAT(check_error(nan), HasSubstr("m.csv:4: column t is not a finite number"));
  EXPECT_THAT(check_error(text_, {.velocity = 150.0}), HasSubstr("exceeds the limit 150"));
}

}  // namespace
}  // namespace takt
