// A lot against the cycle it runs between start-up and drain, and against a makespan bound written
// out here from its own legs (docs/cell-spec.md, "Lot").
#include "takt/cell/lot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "support/input_error.hpp"
#include "support/lot_bounds.hpp"
#include "support/test_cell.hpp"

namespace takt {
namespace {

// Stations c and d serve step "c" as two chambers of 12 s, a process-bound step.
Cell two_chamber_cell() {
  return test::with_two_chambers(test::test_cell(), 12.0);
}

TEST(Lot, ItsSteadyPartRepeatsTheCycleAndItsMakespanKeepsEachStepsBound) {
  constexpr int kWafers = 9;
  const Cell cell = two_chamber_cell();
  const std::vector<std::string> route{"a", "b", "c", "a"};
  const LotResult lot = run_lot(cell, route, kWafers, test::schedule_search());
  ASSERT_EQ(int(lot.wafers.size()), kWafers);
  const CycleResult& cycle = lot.steady;
  const int w = cycle.wafers_per_period;
  ASSERT_EQ(w, 2);
  // Past the start-up and before the drain, wafers k and k + w come out a period apart.
  int repeating = 0;
  for (int k = 1; k + w < kWafers - 2; ++k) {
    EXPECT_NEAR(lot.wafers[std::size_t(k + w)].end - lot.wafers[std::size_t(k)].end, cycle.period_time, 1e-9)
        << "wafer " << k + 1;
    ++repeating;
  }
  ASSERT_GE(repeating, 3);
  // makespan ≥ one wafer's own route (its loaded legs, the fastest chamber's, and its processes) and
  // the rest of the lot through each step's chambers at (p + robot work) apart.
  const double own_route = test::own_route_time(cell, lot.legs, route, "loaded");
  for (const StepLoad& s : cycle.steps) {
    if (!s.robot_work || s.step == route.front()) continue;
    const double m = double(s.stations.size());
    const double bound = own_route + (std::ceil(kWafers / m) - 1.0) * (s.process_time + *s.robot_work);
    EXPECT_GE(lot.makespan, bound - 1e-9) << s.step;
  }
  EXPECT_NEAR(lot.wafers_per_hour, 3600.0 * kWafers / lot.makespan, 1e-9);
  EXPECT_DOUBLE_EQ(lot.first_wafer_out, lot.wafers.front().end);
  EXPECT_DOUBLE_EQ(lot.makespan, lot.wafers.back().end);
}

TEST(Lot, ItsGanttDoesOneThingAtATimeAndTakesEveryWaferThroughEveryStepInOrder) {
  const LotResult lot = run_lot(two_chamber_cell(), {"a", "b", "c", "a"}, 5, test::schedule_search());
  std::map<std::string, std::vector<const GanttActivity*>> by_resource;
  std::map<int, std::vector<const GanttActivity*>> processed;
  for (const GanttActivity& a : lot.gantt) {
    by_resource[a.resource].push_back(&a);
    if (a.activity == "process") processed[*a.wafer].push_back(&a);
  }
  for (auto& [resource, acts] : by_resource) {
    std::sort(acts.begin(), acts.end(), [](auto* x, auto* y) { return x->start < y->start; });
    for (std::size_t i = 1; i < acts.size(); ++i)
      EXPECT_LE(acts[i - 1]->end, acts[i]->start + 1e-9) << resource;
  }
  ASSERT_EQ(processed.size(), 5u);
  for (auto& [wafer, acts] : processed) {
    std::sort(acts.begin(), acts.end(), [](auto* x, auto* y) { return x->start < y->start; });
    ASSERT_EQ(acts.size(), 2u) << wafer;
    EXPECT_EQ(acts[0]->resource, "b") << wafer;
    EXPECT_TRUE(acts[1]->resource == "c" || acts[1]->resource == "d") << wafer;
    EXPECT_NEAR(acts[1]->end - acts[1]->start, 12.0, 1e-9);
  }
  // Wafers leave in order and come back in order.
  for (std::size_t i = 1; i < lot.wafers.size(); ++i) {
    EXPECT_LT(lot.wafers[i - 1].start, lot.wafers[i].start);
    EXPECT_LT(lot.wafers[i - 1].end, lot.wafers[i].end);
  }
}

TEST(Lot, ALotOfNoWafersIsAnError) {
  test::expect_input_error(
      [&] {
        (void)run_lot(test::test_cell(), {"a", "b", "a"}, 0, test::schedule_search());
      },
      {"--wafers", "at least 1"});
}

}  // namespace
}  // namespace takt
