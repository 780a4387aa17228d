#include "takt/cell/cycle.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/input_error.hpp"
#include "support/test_cell.hpp"

namespace takt {
namespace {

TEST(Cycle, LegsSumToTheRobotCycleAndWafersPerHourFollow) {
  const Cell c = test::test_cell();
  const CycleResult r = design_cycle(c, {"a", "b", "c", "a"}, test::quick_search());
  ASSERT_EQ(r.legs.size(), 6u);
  // The pull schedule: c → a, then the empty leg to b; b → c, empty to a; a → b, empty to c.
  const char* order[][2] = {{"c", "a"}, {"a", "b"}, {"b", "c"}, {"c", "a"}, {"a", "b"}, {"b", "c"}};
  double sum = 0.0, sequential = 0.0;
  for (std::size_t i = 0; i < r.legs.size(); ++i) {
    ASSERT_TRUE(r.legs[i].sequential.settled_time()) << i;
    sequential += *r.legs[i].sequential.settled_time();
    EXPECT_EQ(r.legs[i].leg.from.name, order[i][0]) << i;
    EXPECT_EQ(r.legs[i].leg.to.name, order[i][1]) << i;
    EXPECT_EQ(r.legs[i].leg.loaded, i % 2 == 0) << i;
    EXPECT_NEAR(r.legs[i].start_time, sum, 1e-9);
    sum += r.legs[i].designed.transfer_time;
  }
  EXPECT_NEAR(r.robot_cycle_time, sum, 1e-9);
  ASSERT_TRUE(r.sequential_robot_cycle_time);
  EXPECT_NEAR(*r.sequential_robot_cycle_time, sequential, 1e-9);
  EXPECT_NEAR(r.wafers_per_hour, 3600.0 / r.cycle_time, 1e-9);
  // Station b: its wafer leaves on b → c (leg 2), the empty leg after it, and a → b (leg 4) refills it.
  ASSERT_EQ(r.exchange.size(), 3u);
  EXPECT_EQ(r.exchange[1].station, "b");
  EXPECT_NEAR(
      r.exchange[1].exchange,
      r.legs[2].designed.transfer_time + r.legs[3].designed.transfer_time + r.legs[4].designed.transfer_time,
      1e-9);
  // c processes for 20 s: longer than the robot's cycle, so c paces the cell.
  EXPECT_EQ(r.bottleneck, "c");
  EXPECT_NEAR(r.cycle_time, 20.0 + r.exchange[2].exchange, 1e-9);
  // One cycle's trajectory runs every leg back to back and returns to its start.
  const Path path(r.trajectory);
  EXPECT_NEAR(path.duration(), r.robot_cycle_time, 1e-9);
  EXPECT_NEAR(path.target()[Axis::kR], path.start()[Axis::kR], 1e-12);
  EXPECT_NEAR(path.target()[Axis::kZ], path.start()[Axis::kZ], 1e-12);
  EXPECT_NEAR(std::remainder(path.target()[Axis::kTheta] - path.start()[Axis::kTheta], 2 * std::numbers::pi),
              0.0, 1e-12);
}

TEST(Cycle, ALegWhoseSequentialTransferDoesNotSettleLeavesNoSequentialCycle) {
  Cell c = test::test_cell();
  const CycleResult settled = design_cycle(c, {"a", "c"}, test::quick_search());
  ASSERT_EQ(settled.legs.size(), 2u);
  const TransferRun& loaded = settled.legs[0].sequential;
  // A window the loaded leg's sequential transfer rings past, longer than every designed settling.
  double longest_designed = 0.0;
  for (const CycleLeg& leg : settled.legs)
    longest_designed = std::max(longest_designed, leg.designed.settling_time);
  ASSERT_LT(longest_designed, loaded.settling_time);
  c.arm.settling.window = 0.5 * (longest_designed + loaded.settling_time);
  const CycleResult r = design_cycle(c, {"a", "c"}, test::quick_search());
  EXPECT_TRUE(r.legs[0].sequential.not_settled);
  EXPECT_FALSE(r.sequential_robot_cycle_time);
  EXPECT_GT(r.robot_cycle_time, 0.0);
  EXPECT_NEAR(r.robot_cycle_time, r.legs[0].designed.transfer_time + r.legs[1].designed.transfer_time, 1e-9);
}

TEST(Cycle, RouteErrorsNameTheRoute) {
  const Cell c = test::test_cell();
  test::expect_input_error([&] { (void)design_cycle(c, {"a"}, test::quick_search()); }, {"--route", "two"});
  test::expect_input_error(
      [&] {
        (void)design_cycle(c, {"a", "x"}, test::quick_search());
      },
      {"--route", "'x'"});
  test::expect_input_error(
      [&] {
        (void)design_cycle(c, {"a", "b", "b"}, test::quick_search());
      },
      {"--route", "twice in a row"});
  test::expect_input_error(
      [&] {
        (void)design_cycle(c, {"a", "b", "a", "c"}, test::quick_search());
      },
      {"--route", "visited twice"});
}

}  // namespace
}  // namespace takt
