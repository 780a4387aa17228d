#include "takt/io/trajectory_manifest.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"

namespace takt {
namespace {

using ::testing::HasSubstr;

TrajectoryManifest sample_manifest() {
  return {.file = "move.csv",
          .kind = "bezier",
          .rate = 10000.0,
          .samples = 15303,
          .travel_time = 1.5301109889407094,
          .distance = 680.0,
          .final_position = 680.0,
          .sha256 = std::string(64, 'a'),
          .spec_sha256 = std::string(64, 'b'),
          .peak_velocity = 748.9721,
          .peak_acceleration = 1926.355688477006,
          .peak_deceleration = 1574.7636925442148,
          .peak_jerk = 49774.68164552241};
}

TEST(TrajectoryManifest, ReadsBackWhatItWrites) {
  const TrajectoryManifest m = sample_manifest();
  const TrajectoryManifest back = parse_trajectory_manifest(format_trajectory_manifest(m), "m.json");
  EXPECT_EQ(back.file, m.file);
  EXPECT_EQ(back.samples, m.samples);
  EXPECT_EQ(back.travel_time, m.travel_time);  // exactly: JSON numbers round-trip
  EXPECT_EQ(back.peak_acceleration, m.peak_acceleration);
  EXPECT_EQ(back.peak_jerk, m.peak_jerk);
  TrajectoryManifest trapezoid = m;
  trapezoid.peak_jerk.reset();
  EXPECT_FALSE(parse_trajectory_manifest(format_trajectory_manifest(trapezoid), "t.json").peak_jerk);
}

TEST(TrajectoryManifest, RefusesWhatIsNotASidecar) {
  const auto error = [](const std::string& text) {
    return test::input_error_of([&] { (void)parse_trajectory_manifest(text, "s.json"); });
  };
  EXPECT_THAT(error("{"), HasSubstr("s.json: not JSON"));
  EXPECT_THAT(error("[1, 2]"), HasSubstr("not a JSON object"));
  EXPECT_THAT(error("{\"format\": \"other\"}"), HasSubstr("format is \"other\""));
  std::string text = format_trajectory_manifest(sample_manifest());
  EXPECT_THAT(error(text.replace(text.find("\"samples\": 15303"), 16, "\"samples\": -3")),
              HasSubstr("samples has the wrong type"));
  // A number beyond any C++ type (the fuzzer's find): an InputError, not a crash.
  text = format_trajectory_manifest(sample_manifest());
  EXPECT_THAT(error(text.replace(text.find("680.0"), 5, "5e00000000000000001000000000000000000000000000")),
              HasSubstr("not a sidecar"));
  text = format_trajectory_manifest(sample_manifest());
  EXPECT_THAT(error(text.replace(text.find("\"samples\": 15303"), 16, "\"samples\": 18446744073709551615")),
              HasSubstr("at most 1e8"));
}

}  // namespace
}  // namespace takt
