// Move files: what they hold, what they default, what they refuse (naming the key), and that the
// move a design writes reads back as the same move.
#include "takt/spec/move_file.hpp"

#include <gtest/gtest.h>

#include "support/input_error.hpp"
#include "takt/coordinated/move_metrics.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

constexpr std::string_view kRetract = R"(kind = "move"
[start]
r = 660.0
[target]
r = 300.0
theta = 1.0
[axis.r]
kind = "time-optimal"
[axis.r.limits]
velocity = 800.0
acceleration = 1500.0
jerk = 30000.0
[axis.theta]
kind = "bezier"
velocity = 2.0
[axis.theta.accel]
degree = 3
time = 0.3
ratios = [0.4]
)";

std::string with(std::string_view extra) {
  return std::string(kRetract) + std::string(extra);
}

TEST(MoveFile, ReadsTheAxesAndDefaults) {
  EXPECT_TRUE(is_move_text(kRetract));
  EXPECT_FALSE(is_move_text("kind = \"bezier\"\n"));
  EXPECT_FALSE(is_move_text("kind = [\n"));
  const MoveSpec spec = parse_move_spec(kRetract, "m.toml");
  EXPECT_EQ(spec.sync, Sync::kTime);
  EXPECT_EQ(spec.wafer.friction_coefficient, 0.21);
  EXPECT_EQ(spec.wafer.safety_factor, 1.2);
  EXPECT_EQ(spec.start[Axis::kTheta], 0.0);
  EXPECT_EQ(spec.axes[Axis::kR]->profile.distance(), 360.0);
  EXPECT_EQ(spec.axes[Axis::kR]->limits->deceleration, 1500.0);
  EXPECT_EQ(spec.axes[Axis::kTheta]->profile.kind(), ProfileKind::kBezier);
  EXPECT_FALSE(spec.axes[Axis::kZ].has_value());
}

TEST(MoveFile, RefusesWhatItCannotUseNamingTheKey) {
  const auto error = [](const std::string& text, std::initializer_list<std::string_view> pieces) {
    test::expect_input_error([&] { (void)make_move(parse_move_spec(text, "m.toml"), "m.toml"); }, pieces);
  };
  error(with("[axis.phi]\nkind = \"time-optimal\"\n"), {"m.toml", "axis.phi", "allowed: r, theta, z"});
  error(with("[wafer]\nmass = 0.1\n"), {"wafer.mass", "allowed: friction_coefficient, safety_factor"});
  error(with("[wafer]\nsafety_factor = 0.9\n"), {"wafer.safety_factor", ">= 1"});
  error("sync = \"lockstep\"\n" + std::string(kRetract), {"sync", "\"time\", \"phase\" or \"none\""});
  std::string offset(kRetract);
  offset.insert(offset.find("[axis.r.limits]"), "offset = 0.2\n");
  error(offset, {"axis.r.offset", "sync = \"none\""});
  std::string distance(kRetract);
  distance.insert(distance.find("[axis.r.limits]"), "distance = 360.0\n");
  error(distance, {"axis.r.distance", "|target − start|"});
  std::string phase = "sync = \"phase\"\n" + std::string(kRetract);
  error(phase, {"sync = \"phase\"", "axis.theta is bezier"});
  std::string negative(kRetract);
  negative.replace(negative.find("r = 300.0"), 9, "r = -5.0");
  error(negative, {"target.r", ">= 0"});
  std::string missing(kRetract);
  missing.replace(missing.find("theta = 1.0"), 11, "z = 4.0");
  error(missing, {"axis.z is missing"});
  std::string bad_limit(kRetract);
  bad_limit.replace(bad_limit.find("velocity = 800.0"), 16, "velocity = -1.0");
  error(bad_limit, {"axis.r", "limits.velocity"});
}

TEST(MoveFile, ADesignedMoveReadsBackAsTheSameMove) {
  MoveSpec spec;
  spec.start[Axis::kR] = 660.0;
  spec.target[Axis::kR] = 300.0;
  spec.target[Axis::kTheta] = 3.141592653589793;
  spec.sync = Sync::kNone;
  spec.wafer.safety_factor = 1.3;
  const MotionLimits r{519.1, 772.4, 1097.8, 14060.0, 2060.3};
  const MotionLimits th{2.3432545397018902, 2.3176878997621873, 4.239664993278141, 50.467677024722974,
                        23.4339};
  spec.axes[Axis::kR] =
      AxisSpec{Profile(ProfileKind::kTimeOptimal, time_optimal_profile(360.0, r)), r, 0.0040792280177609185};
  spec.axes[Axis::kTheta] =
      AxisSpec{Profile(ProfileKind::kTimeOptimal, time_optimal_profile(3.141592653589793, th)), th, 0.0};
  const std::string text = format_move_spec(spec, "a design");
  const Move back = make_move(parse_move_spec(text, "best.toml"), "best.toml");
  const Move original(spec);
  EXPECT_EQ(back.duration(), original.duration());
  EXPECT_EQ(compute_move_metrics(back).min_slip_margin, compute_move_metrics(original).min_slip_margin);
  EXPECT_EQ(back.wafer().safety_factor, 1.3);
  EXPECT_EQ(back.axis(Axis::kR)->start_time, 0.0040792280177609185);
}

}  // namespace
}  // namespace takt
