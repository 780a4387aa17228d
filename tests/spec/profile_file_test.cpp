#include "takt/spec/profile_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "support/input_error.hpp"
#include "support/tolerances.hpp"
#include "takt/error.hpp"
#include "takt/metrics/profile_metrics.hpp"

namespace takt {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string spec_error_of(const std::string& text) {
  return test::input_error_of([&] { (void)parse_profile_spec(text, "spec.toml"); });
}

constexpr const char* kTable9 = R"(
kind = "bezier"
distance = 680.0
velocity = 748.9721
[accel]
degree = 5
time = 0.4554
ratios = [0.16, 0.24, 0.44]
[decel]
degree = 3
time = 0.7890
ratios = [0.3972]
)";

TEST(ProfileSpec, ReadsTheIssuesExampleSpec) {
  const Profile p = parse_profile_spec(kTable9, "spec.toml");
  ASSERT_NE(p.bezier(), nullptr);
  EXPECT_NEAR(p.duration(), 1.53011, 5e-6);
  EXPECT_EQ(p.bezier()->decel().degree(), 3);
}

TEST(ProfileSpec, ErrorsNameTheFileTheKeyAndTheReason) {
  EXPECT_THAT(spec_error_of("kind = \"bezier\"\ndistance = 1\n"),
              AllOf(StartsWith("spec.toml: "), HasSubstr("velocity is missing")));
  EXPECT_THAT(spec_error_of("kind = \"bezier\"\ndistance = 1\nvelocity = 1\n[accel]\ndegree = 3\ntime = "
                            "0.5\nratios = [0.4]\nspeed = 2\n"),
              HasSubstr("unknown key 'accel.speed'"));
  EXPECT_THAT(spec_error_of("kind = \"bezier\"\ndistance = -1\nvelocity = 1\n[accel]\ndegree = 3\ntime = "
                            "0.5\nratios = [0.4]\n"),
              HasSubstr("distance must be a finite number in [1e-06, 1e+06]"));
  EXPECT_THAT(spec_error_of("kind = \"bezier\"\ndistance = nan\nvelocity = 1\n[accel]\ndegree = 3\ntime = "
                            "0.5\nratios = [0.4]\n"),
              HasSubstr("distance must be a finite number"));
  EXPECT_THAT(spec_error_of("kind = \"bezier\"\ndistance = 1\nvelocity = \"fast\"\n"),
              HasSubstr("velocity must be a number (got a string)"));
  EXPECT_THAT(
      spec_error_of(
          "kind = \"bezier\"\ndistance = 1\nvelocity = 1\n[accel]\ndegree = 2\ntime = 0.5\nratios = []\n"),
      HasSubstr("accel.degree"));
  EXPECT_THAT(spec_error_of("kind = \"bezier\"\ndistance = 1\nvelocity = 1\n[accel]\ndegree = 3.0\ntime = "
                            "0.5\nratios = [0.4]\n"),
              HasSubstr("accel.degree must be an integer"));
  EXPECT_THAT(spec_error_of("kind = \"warp\"\ndistance = 1\n"), HasSubstr("kind must be one of"));
  EXPECT_THAT(spec_error_of(
                  "kind = \"trapezoid\"\ndistance = 1\n[limits]\nvelocity = 1\nacceleration = 1\njerk = 5\n"),
              HasSubstr("unknown key 'limits.jerk'"));
  EXPECT_THAT(spec_error_of("kind = \"time-optimal\"\ndistance = 1\nvelocity = 3\n[limits]\nvelocity = "
                            "1\nacceleration = 1\njerk = 5\n"),
              HasSubstr("unknown key 'velocity'"));
  EXPECT_THAT(spec_error_of("kind = \"bezier\"\ndistance = [1\n"),
              AllOf(StartsWith("spec.toml:2:"), HasSubstr("TOML syntax error")));
}

TEST(ProfileSpec, LimitDefaultsFollowTheFormat) {
  const Profile p = parse_profile_spec(
      "kind = \"time-optimal\"\ndistance = 680\n[limits]\nvelocity = 800\nacceleration = 1709\njerk = "
      "20000\n",
      "x");
  const ProfileMetrics m = compute_metrics(p);
  EXPECT_DOUBLE_EQ(m.peak_deceleration, 1709.0);  // deceleration defaults to acceleration
  EXPECT_DOUBLE_EQ(m.peak_jerk, 20000.0);
}

TEST(ProfileSpec, EveryPaperExampleLoads) {
  for (const char* name : {"cubic_linear", "cubic_rotational", "quintic_linear", "quintic_rotational",
                           "quintic_cubic_linear", "scurve_cubic_linear", "scurve_cubic_rotational",
                           "scurve_quintic_linear", "scurve_quintic_rotational",
                           "scurve_quintic_cubic_linear", "time_optimal_linear", "trapezoid_linear"}) {
    const auto path = std::filesystem::path(TAKT_EXAMPLES_DIR) / (std::string(name) + ".toml");
    EXPECT_NO_THROW((void)load_profile_spec(path)) << path;
  }
}

}  // namespace
}  // namespace takt
