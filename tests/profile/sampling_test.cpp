#include "takt/profile/sampling.hpp"

#include <gtest/gtest.h>

#include "support/paper_moves.hpp"
#include "takt/error.hpp"
#include "takt/profile/trapezoid.hpp"

namespace takt {
namespace {

using test::table9;

TEST(Sampling, RowsAtKOverRateThenTheExactEnd) {
  const Profile p = table9();
  const auto samples = sample(p, 1000.0);
  // T = 1.53011 s: k = 0 … 1530, then T itself.
  ASSERT_EQ(samples.size(), 1532u);
  EXPECT_EQ(samples.size(), sample_count(p, 1000.0));
  for (size_t k = 0; k + 1 < samples.size(); ++k) {
    EXPECT_EQ(samples[k].time, double(k) / 1000.0);
    const State s = p.at(samples[k].time);
    EXPECT_NEAR(samples[k].state.position, s.position, 1e-11 * 680.0);
    EXPECT_NEAR(samples[k].state.acceleration, s.acceleration, 1e-9 * 2000.0);
  }
  EXPECT_EQ(samples.back().time, p.duration());
  EXPECT_EQ(samples.back().state.position, 680.0);
  EXPECT_EQ(samples.back().state.velocity, 0.0);
}

TEST(Sampling, ADurationOnTheGridIsNotSampledTwice) {
  // A trapezoid that peaks below its velocity limit: T = 2·√(S/a) = 1 s exactly.
  const Profile p(ProfileKind::kTrapezoid, trapezoid_profile(1.0, {10.0, 4.0, 4.0, 0.0, 0.0}));
  ASSERT_EQ(p.duration(), 1.0);
  const auto samples = sample(p, 10.0);
  ASSERT_EQ(samples.size(), 11u);  // 0, 0.1, …, 0.9, then 1 once
  EXPECT_EQ(samples[9].time, 0.9);
  EXPECT_EQ(samples[10].time, 1.0);
}

TEST(Sampling, RejectsBadRatesAndTooManySamples) {
  const Profile p = table9();
  EXPECT_THROW((void)sample(p, 0.0), InputError);
  EXPECT_THROW((void)sample(p, -10.0), InputError);
  EXPECT_THROW((void)sample(p, NAN), InputError);
  EXPECT_THROW((void)sample(p, 1e12), InputError);
}

}  // namespace
}  // namespace takt
