// Knot files as controllers and `takt check` read them: the CSV reads back exactly; a Galil program
// parses with a small grammar, its segment counts add up to the distance in counts and its times are
// even samples in range; a PMAC program parses and ends at the distance; the check refuses a
// tampered knot, a cut file and a wrong checksum, and holds the limits between knots.
#include "takt/export/knot_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "support/files.hpp"
#include "support/input_error.hpp"
#include "support/paper_moves.hpp"
#include "takt/export/controller_program.hpp"
#include "takt/export/knot_check.hpp"
#include "takt/export/knot_manifest.hpp"
#include "takt/export/knot_placement.hpp"
#include "takt/io/sha256.hpp"
#include "takt/profile/profile.hpp"
#include "takt/profile/synchronization.hpp"

namespace takt {
namespace {

constexpr double kCountsPerMm = 1000.0;

using test::table9;

KnotFile table9_knots(KnotInterpolation kind, std::optional<double> period = std::nullopt) {
  const Profile p = period ? with_duration_multiple(table9(), std::nullopt, *period) : table9();
  return {{"position"}, place_knots(knot_source(p), {kind, 1e-3, period}).table};
}

TEST(KnotFile, ReadsBackExactly) {
  for (const auto kind : {KnotInterpolation::kCubicHermite, KnotInterpolation::kQuinticHermite}) {
    const KnotFile file = table9_knots(kind);
    const double one = 1.0;
    const std::string text = format_knot_csv(file, std::span(&one, 1));
    EXPECT_TRUE(text.starts_with(kind == KnotInterpolation::kCubicHermite
                                     ? "t,position,velocity\n"
                                     : "t,position,velocity,acceleration\n"));
    const KnotFile back = parse_knot_csv(text, "x.csv");
    EXPECT_EQ(back.table.interpolation, kind);
    EXPECT_EQ(back.table.times, file.table.times);
    for (std::size_t i = 0; i < file.table.knots(); ++i) {
      EXPECT_EQ(back.table.lanes[0][i].position, file.table.lanes[0][i].position);
      EXPECT_EQ(back.table.lanes[0][i].velocity, file.table.lanes[0][i].velocity);
    }
  }
  EXPECT_EQ(knot_columns(std::vector<std::string>{"r", "theta"}, KnotInterpolation::kCubicHermite),
            (std::vector<std::string>{"t", "r", "r_velocity", "theta", "theta_velocity"}));
  test::expect_input_error([] { (void)parse_knot_csv("t,position,velocity\n0,0\n", "x.csv"); }, {"x.csv:2"});
  test::expect_input_error([] { (void)parse_knot_csv("t,position,velocity\n0,0,0", "x.csv"); }, {"cut"});
  test::expect_input_error([] { (void)parse_knot_csv("t,x\n", "x.csv"); }, {"x.csv:1"});
}

TEST(GalilProgram, CountsAddUpAndTimesAreEvenSamplesInRange) {
  const KnotFile file = table9_knots(KnotInterpolation::kCubicHermite, 2.0 / 1024.0);
  const ControllerAxis axis{"A", kCountsPerMm};
  const std::string program = galil_program(file, std::span(&axis, 1), "test");
  std::istringstream in(program);
  std::string line;
  const std::regex pv(R"(PVA=(-?\d+),(-?\d+),(\d+))");
  long long counts = 0, segments = 0;
  bool closed = false, begun = false;
  while (std::getline(in, line)) {
    std::smatch m;
    if (line.starts_with("'") || line == "#TAKT" || line == "EN") continue;
    if (line == "BTA") {
      begun = true;
      continue;
    }
    ASSERT_TRUE(std::regex_match(line, m, pv)) << line;
    const long long n = std::stoll(m[1]), t = std::stoll(m[3]);
    if (t == 0) {
      closed = true;
      continue;
    }
    EXPECT_FALSE(closed);
    EXPECT_EQ(t % 2, 0);
    EXPECT_GE(t, 2);
    EXPECT_LE(t, 2048);
    counts += n;
    ++segments;
  }
  EXPECT_TRUE(closed && begun);
  EXPECT_EQ(counts, std::llround(680.0 * kCountsPerMm));
  EXPECT_EQ(segments, (long long)file.table.knots() - 1);
  EXPECT_LT(segments, 255);
}

TEST(GalilProgram, MoreSegmentsThanABufferIsAnError) {
  KnotFile file{{"position"}, {KnotInterpolation::kCubicHermite, {}, {{}}}};
  for (int i = 0; i <= 300; ++i) {
    file.table.times.push_back(i * 2.0 / 1024.0);
    file.table.lanes[0].push_back({double(i), i == 0 || i == 300 ? 0.0 : 500.0, 0.0, 0.0});
  }
  const ControllerAxis axis{"A", kCountsPerMm};
  test::expect_input_error([&] { (void)galil_program(file, std::span(&axis, 1), ""); },
                           {"--tolerance", "255"});
}

TEST(PmacProgram, ParsesAndEndsAtTheDistance) {
  const KnotFile file = table9_knots(KnotInterpolation::kCubicHermite, 0.001);
  const ControllerAxis axis{"X", kCountsPerMm};
  const std::string program = pmac_program(file, std::span(&axis, 1), "test");
  std::istringstream in(program);
  std::string line;
  const std::regex point(R"(X(-?\d+\.\d+):(-?\d+\.\d+))"), pvt(R"(PVT(\d+))");
  double last = -1.0, total_ms = 0.0, segment_ms = 0.0;
  int points = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (line.starts_with(";") || line == "CLOSE" || line == "OPEN PROG 1 CLEAR" || line == "ABS") continue;
    if (std::regex_match(line, m, pvt)) {
      segment_ms = std::stod(m[1]);
      continue;
    }
    ASSERT_TRUE(std::regex_match(line, m, point)) << line;
    last = std::stod(m[1]);
    total_ms += segment_ms;
    ++points;
  }
  EXPECT_EQ(points, int(file.table.knots()) - 1);
  EXPECT_NEAR(last, 680.0 * kCountsPerMm, 1e-4);
  EXPECT_NEAR(total_ms / 1000.0, file.table.times.back(), 1e-9);
}

class KnotCheckFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_folder("knot-check");
    file_ = dir_ / "k.csv";
    const KnotFile knots = table9_knots(KnotInterpolation::kCubicHermite);
    const double one = 1.0;
    text_ = format_knot_csv(knots, std::span(&one, 1));
    write(text_);
    Sha256 hash;
    hash.update(text_);
    manifest_ = KnotManifest{.file = "k.csv",
                             .export_format = "pvt",
                             .kind = "bezier",
                             .unit = "mm",
                             .knots = (long long)knots.table.knots(),
                             .travel_time = knots.table.times.back(),
                             .tolerance = 1e-3,
                             .sha256 = hash.hex_digest()};
    manifest_.lanes.push_back({.name = "position",
                               .final_position = 680.0,
                               .max_velocity_error = 1.0,
                               .max_acceleration_error = 100.0,
                               .peak_velocity = 748.9721,
                               .peak_acceleration = 1926.36,
                               .peak_deceleration = 1574.77});
  }
  void write(const std::string& text) const { std::ofstream(file_, std::ios::binary) << text; }
  std::filesystem::path dir_, file_;
  std::string text_;
  KnotManifest manifest_;
};

TEST_F(KnotCheckFiles, PassesAsWrittenAndThroughItsSidecarText) {
  const KnotManifest back = parse_knot_manifest(format_knot_manifest(manifest_), "k.csv.json");
  const KnotCheck check = check_knot_file(file_, back);
  EXPECT_EQ(check.knots, manifest_.knots);
  EXPECT_EQ(check.lanes[0].final_position, 680.0);
  EXPECT_GT(check.lanes[0].peak_acceleration, 1900.0);
}

TEST_F(KnotCheckFiles, RefusesATamperedKnotACutFileAndAWrongChecksum) {
  std::string tampered = text_;
  tampered[tampered.find('\n', 30) - 2] ^= 1;  // one digit of a knot
  write(tampered);
  test::expect_input_error([&] { (void)check_knot_file(file_, manifest_); }, {"SHA-256"});
  write(text_.substr(0, text_.size() / 2));
  test::expect_input_error([&] { (void)check_knot_file(file_, manifest_); }, {"SHA-256"});
  test::expect_input_error([&] { (void)check_knot_file(file_, std::nullopt); }, {"k.csv"});
  write(text_);
  KnotManifest wrong = manifest_;
  wrong.sha256[0] = wrong.sha256[0] == '0' ? '1' : '0';
  test::expect_input_error([&] { (void)check_knot_file(file_, wrong); }, {"SHA-256"});
}

TEST_F(KnotCheckFiles, HoldsTheLimitsBetweenKnotsNotOnlyAtThem) {
  const KnotFile knots = parse_knot_csv(text_, "k.csv");
  double at_knots = 0.0;
  for (const State& s : knots.table.lanes[0]) at_knots = std::max(at_knots, s.velocity);
  const KnotCheck check = check_knot_file(file_, std::nullopt);
  // A limit between the knots' largest velocity and the interpolation's peak fails: the cubics
  // overshoot the cruise velocity between knots, which a check of the knots alone would miss.
  ASSERT_GT(check.lanes[0].peak_velocity, at_knots * (1 + 1e-12));
  const double limit = 0.5 * (at_knots + check.lanes[0].peak_velocity);
  test::expect_input_error([&] { (void)check_knot_file(file_, std::nullopt, {.velocity = limit}); },
                           {"--velocity"});
  test::expect_input_error([&] { (void)check_knot_file(file_, std::nullopt, {.acceleration = 1000.0}); },
                           {"--acceleration"});
  EXPECT_NO_THROW(
      (void)check_knot_file(file_, std::nullopt, {.acceleration = 2000.0, .deceleration = 1600.0}));
}

}  // namespace
}  // namespace takt
