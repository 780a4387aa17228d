#include "takt/math/bisection.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace takt {
namespace {

TEST(Bisection, BracketsTheCrossingOfAMonotonePredicate) {
  const double root = std::sqrt(2.0);
  const Bracket b = bisect(
      {0.0, 2.0}, [&](double x) { return x * x < 2.0; }, 200, 1e-12);
  EXPECT_LE(b.lo, root);
  EXPECT_GE(b.hi, root);
  EXPECT_LE(b.hi - b.lo, 1e-12);
}

TEST(Bisection, StopsAtTheHalvingCountOrTheWidthWhicheverComesFirst) {
  int calls = 0;
  const Bracket few = bisect(
      {0.0, 1.0}, [&](double) { return ++calls, true; }, 3, 0.0);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(few.lo, 0.875);  // always the upper half: 1/2, 3/4, 7/8
  EXPECT_EQ(few.hi, 1.0);
  calls = 0;
  const Bracket wide = bisect(
      {0.0, 1.0}, [&](double) { return ++calls, false; }, 100, 0.25);
  EXPECT_EQ(calls, 2);  // 1 → 1/2 → 1/4, no longer wider than the width
  EXPECT_EQ(wide.hi, 0.25);
}

TEST(Bisection, MidpointsAreTheExactHalvesSoIteratesReproduce) {
  // Each midpoint is (lo + hi)/2 of the current ends: for dyadic ends the iterates are exact.
  const Bracket b = bisect(
      {-1.0, 3.0}, [](double x) { return x < 0.3; }, 10, 0.0);
  EXPECT_EQ(b.hi - b.lo, 4.0 / 1024.0);
  EXPECT_LT(b.lo, 0.3);
  EXPECT_GE(b.hi, 0.3);
}

}  // namespace
}  // namespace takt
