#include "takt/spec/design_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

using ::testing::HasSubstr;

constexpr const char* kBatch = R"(
[limits]
velocity = 800.0
motor_time_constant = 0.42
acceleration = 1709.14
[optimizer]
seed = 4

[[move]]
name = "a"
distance = 680.0

[[move]]
name = "b"
distance = 1.5
limits = { velocity = 1.2, deceleration = 1500.0 }
accel = { degree = 5 }
)";

TEST(DesignSpec, BatchMovesStartFromTheDefaultsAndOverrideKeyByKey) {
  const DesignInput input = parse_design_input(kBatch, "batch.toml");
  ASSERT_TRUE(input.batch);
  ASSERT_EQ(input.moves.size(), 2u);
  const DesignSpec& a = input.moves[0].spec;
  const DesignSpec& b = input.moves[1].spec;
  EXPECT_EQ(input.moves[1].name, "b");
  EXPECT_EQ(a.limits.distance, 680.0);
  EXPECT_EQ(a.limits.velocity, 800.0);
  EXPECT_EQ(a.limits.deceleration, 1709.14);  // defaults to the acceleration limit
  EXPECT_EQ(b.limits.velocity, 1.2);
  EXPECT_EQ(b.limits.motor_time_constant, 0.42);  // from the defaults
  EXPECT_EQ(b.limits.deceleration, 1500.0);
  EXPECT_EQ(b.accel.degree, 5);
  EXPECT_EQ(b.optimizer.seed, 4u);
}

TEST(DesignSpec, SingleSpecIsNotABatch) {
  const DesignInput input = parse_design_input(
      "distance = 680.0\n[limits]\nvelocity = 800.0\nmotor_time_constant = 0.42\nacceleration = 1709.14\n",
      "d.toml");
  EXPECT_FALSE(input.batch);
  ASSERT_EQ(input.moves.size(), 1u);
  EXPECT_EQ(input.moves[0].spec.accel.degree, 3);
}

TEST(DesignSpec, BatchErrorsNameTheMove) {
  auto error_of = [](const std::string& text) {
    return test::input_error_of([&] { (void)parse_design_input(text, "batch.toml"); });
  };
  const std::string defaults =
      "[limits]\nvelocity = 800.0\nmotor_time_constant = 0.42\nacceleration = 1709.14\n";
  EXPECT_THAT(error_of(defaults + "[[move]]\nname = \"x\"\ndistance = -1.0\n"),
              HasSubstr("move \"x\": distance"));
  EXPECT_THAT(
      error_of(defaults + "[[move]]\nname = \"x\"\ndistance = 1\n[[move]]\nname = \"x\"\ndistance = 2\n"),
      HasSubstr("used twice"));
  EXPECT_THAT(error_of(defaults + "[[move]]\nname = \"../up\"\ndistance = 1\n"), HasSubstr(".name must be"));
  EXPECT_THAT(error_of(defaults + "[[move]]\ndistance = 1\n"), HasSubstr("move[0].name is missing"));
}

}  // namespace
}  // namespace takt
