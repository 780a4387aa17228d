// A lot in a dual-blade robot's swap sequence, against the cycle it runs between start-up and drain, a
// makespan bound written out here from its own legs, a walk of what each blade and chamber holds leg
// by leg, and the wafers' margins recomputed from the blades' paths (docs/cell-spec.md, "Lot";
// docs/method.md §24).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "support/lot_bounds.hpp"
#include "support/polar_wafer.hpp"
#include "support/test_cell.hpp"
#include "takt/cell/lot.hpp"

namespace takt {
namespace {

constexpr int kWafers = 9;
// The last wafers return in rounds in which the FOUP has none left to give, and its place alone is
// quicker than its swap: those in c's two chambers as it gives the last, and the last.
constexpr int kDraining = 3;
constexpr double kSampling = 1e-3;  // [s]

// Two stacked blades; stations c and d serve step "c" as two chambers of 12 s.
Cell dual_cell() {
  Cell c = test::with_two_chambers(test::test_cell(), 12.0);
  c.blades = {{"A", 0.0, 0.0}, {"B", 0.0, 12.0}};
  return c;
}

// Two swaps a round, so that the blades pick at the same steps every round: a few designs.
const std::vector<std::string> kRoute{"a", "c", "a"};

const LotResult& swap_lot_run() {
  static const LotResult lot =
      run_lot(dual_cell(), kRoute, kWafers, test::schedule_search(), {}, Sequence::kSwap);
  return lot;
}

TEST(SwapLot, ItsSteadyPartRepeatsTheSwapCycleAndItsMakespanKeepsEachStepsBound) {
  const Cell cell = dual_cell();
  const LotResult& lot = swap_lot_run();
  ASSERT_EQ(lot.sequence, Sequence::kSwap);
  ASSERT_EQ(int(lot.wafers.size()), kWafers);
  const CycleResult& cycle = lot.steady;
  const int w = cycle.wafers_per_period;
  ASSERT_EQ(w, 2);
  // Past the start-up and before the drain, wafers k and k + w come out a period apart.
  int repeating = 0;
  for (int k = 1; k + w < kWafers - kDraining; ++k) {
    EXPECT_NEAR(lot.wafers[std::size_t(k + w)].end - lot.wafers[std::size_t(k)].end, cycle.period_time, 1e-9)
        << "wafer " << k + 1;
    ++repeating;
  }
  ASSERT_GE(repeating, 3);
  // A wafer rides at least the fastest carry between each two steps and is processed at each; the
  // rest of the lot passes each step's chambers (p + robot work) apart.
  const double own_route = test::own_route_time(cell, lot.legs, kRoute, "carry");
  for (const StepLoad& s : cycle.steps) {
    if (!s.robot_work || s.step == kRoute.front()) continue;
    const double m = double(s.stations.size());
    EXPECT_GE(lot.makespan,
              own_route + (std::ceil(kWafers / m) - 1.0) * (s.process_time + *s.robot_work) - 1e-9)
        << s.step;
  }
  EXPECT_NEAR(lot.wafers_per_hour, 3600.0 * kWafers / lot.makespan, 1e-9);
  EXPECT_DOUBLE_EQ(lot.first_wafer_out, lot.wafers.front().end);
  EXPECT_DOUBLE_EQ(lot.makespan, lot.wafers.back().end);
  for (std::size_t k = 1; k < lot.wafers.size(); ++k) EXPECT_LT(lot.wafers[k - 1].start, lot.wafers[k].start);
}

TEST(SwapLot, EachLegFindsItsBladesAndChambersAsItNeedsThemAndLeavesThemEmpty) {
  const LotResult& lot = swap_lot_run();
  std::array<bool, kBlades> holds{};  // what each blade carries, walked leg by leg
  std::map<std::string, bool> full;   // what each chamber holds (the FOUP gives and takes any)
  std::map<std::string, int> picks;   // per step
  const std::string foup = kRoute.front();
  ASSERT_EQ(lot.legs.front().kind, "swap");
  EXPECT_EQ(lot.legs.front().half, SwapHalf::kPick);
  EXPECT_EQ(lot.legs.back().half, SwapHalf::kPlace);
  EXPECT_EQ(lot.legs.back().leg.from.name, foup);
  for (std::size_t i = 0; i < lot.legs.size(); ++i) {
    const CycleLeg& leg = lot.legs[i];
    const std::string& s = leg.leg.from.name;
    const std::size_t picker = leg.picker, placer = 1 - leg.picker;
    if (leg.kind == "swap") {
      const bool picks_here = leg.half != SwapHalf::kPlace, places_here = leg.half != SwapHalf::kPick;
      if (picks_here) {
        EXPECT_FALSE(holds[picker]) << i;
        EXPECT_TRUE(s == foup || full[s]) << i;
        holds[picker] = true;
        full[s] = false;
        ++picks[leg.leg.from.step_name()];
      }
      EXPECT_EQ(holds[placer], places_here) << i;
      if (places_here) {
        EXPECT_TRUE(s == foup || !full[s]) << i;
        holds[placer] = false;
        full[s] = s != foup;
      }
    } else {
      ASSERT_TRUE(leg.kind == "carry" || leg.kind == "empty") << leg.kind;
      const std::size_t carrier = leg.blade == "A" ? 0 : 1;
      EXPECT_EQ(holds[carrier], leg.kind == "carry") << i;
      EXPECT_FALSE(holds[1 - carrier]) << i;
      EXPECT_EQ(lot.legs[i + 1].kind, "swap");  // every move ends where a swap starts
    }
  }
  EXPECT_FALSE(holds[0] || holds[1]);
  for (const auto& [station, has] : full) EXPECT_FALSE(has) << station;
  for (const std::string step : {"a", "c"}) EXPECT_EQ(picks[step], kWafers) << step;
}

TEST(SwapLot, EveryWaferKeepsItsMarginOnItsBladeAndOneBladeAtATimeIsInAStation) {
  const Cell cell = dual_cell();
  const LotResult& lot = swap_lot_run();
  const SlipCondition& w = cell.wafer;
  std::set<std::string> halves_seen;
  for (const CycleLeg& leg : lot.legs) {
    ASSERT_TRUE(leg.blades) << leg.kind;
    const std::array<Path, kBlades> blade{Path(leg.blades->a), Path(leg.blades->b)};
    if (leg.kind == "swap" && leg.half != SwapHalf::kBoth)
      halves_seen.insert(leg.half == SwapHalf::kPick ? "pick" : "place");
    for (std::size_t i = 0; i < kBlades; ++i) {
      for (const auto& [from, until] : leg.carried[i]) {
        for (double t = from; t <= until; t += kSampling)
          EXPECT_GE(test::margin_from_axes(blade[i].at(t), w.friction_coefficient, w.gravity),
                    w.safety_factor * (1 - 1e-6))
              << leg.kind << " at " << leg.leg.from.name << ", blade " << i << ", t = " << t;
      }
    }
    const double clearance = leg.leg.from.clearance + 1e-9;
    for (double t = 0.0; leg.kind == "swap" && t <= leg.designed.transfer_time; t += kSampling)
      EXPECT_FALSE(blade[0].axis_at(Axis::kR, t).position > clearance &&
                   blade[1].axis_at(Axis::kR, t).position > clearance)
          << leg.leg.from.name << " at t = " << t;
  }
  EXPECT_EQ(halves_seen, (std::set<std::string>{"pick", "place"}));
}

TEST(SwapLot, AutoRunsTheShorterLotOfBothSequences) {
  const LotResult lot = run_lot(dual_cell(), kRoute, kWafers, test::schedule_search(), {}, Sequence::kAuto);
  ASSERT_EQ(lot.steady.options.size(), 2u);
  const SequenceOption& backward = lot.steady.options[0];
  const SequenceOption& swap = lot.steady.options[1];
  ASSERT_TRUE(backward.makespan && swap.makespan);
  EXPECT_DOUBLE_EQ(*swap.makespan, swap_lot_run().makespan);  // the same designs, the same lot
  EXPECT_EQ(lot.sequence, *backward.makespan < *swap.makespan ? Sequence::kBackward : Sequence::kSwap);
  EXPECT_DOUBLE_EQ(lot.makespan, std::min(*backward.makespan, *swap.makespan));
}

}  // namespace
}  // namespace takt
