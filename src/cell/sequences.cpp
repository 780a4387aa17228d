// The order in which the robot serves a route: each sequence's period and lot, backward and swap
// (docs/cell-spec.md, "Cycle" and "Lot"; docs/method.md §24).
#include <numeric>
#include <optional>

#include "cycle_schedule.hpp"
#include "leg_designs.hpp"

namespace takt {

const Station* chamber_of(const RouteSteps& route, std::size_t i, int round) {
  const std::size_t k = route.names.size() - 1;
  const auto& c = route.chambers[route.closes && i == k ? 0 : i];
  return c[std::size_t(round) % c.size()];
}

int entered_round(const RouteSteps& route, std::size_t i, int round) {
  for (std::size_t j = 1; j <= i; ++j) round -= int(route.chambers[j].size());
  return round;
}

std::vector<PlannedLeg> backward_period(const RouteSteps& route, int rounds) {
  const std::size_t k = route.names.size() - 1;
  const auto chamber = [&](std::size_t i, int round) { return chamber_of(route, i, round); };
  std::vector<PlannedLeg> out;
  for (int n = 0; n < rounds; ++n) {
    for (std::size_t step = k; step-- > 0;) {
      out.push_back({chamber(step, n), chamber(step + 1, n), true, entered_round(route, step, n)});
      const Station* next_pick = step >= 1 ? chamber(step - 1, n) : chamber(k - 1, n + 1);
      out.push_back({chamber(step + 1, n), next_pick, false, 0});
    }
  }
  return out;
}

std::vector<PlannedLeg> backward_lot(const RouteSteps& route, int wafers) {
  const std::size_t k = route.names.size() - 1;
  const auto chamber = [&](std::size_t i, int round) { return chamber_of(route, i, round); };
  // Wafer w leaves step i in round w + (the rounds it stays in the steps before and at i).
  int stays = 0;
  for (std::size_t j = 1; j < k; ++j) stays += int(route.chambers[j].size());
  std::vector<PlannedLeg> loaded;
  for (int n = 0; n < wafers + stays; ++n) {
    int before = stays;  // the rounds wafer w has stayed in steps 1 … i, for i = k − 1 down to 0
    for (std::size_t step = k; step-- > 0;) {
      const int w = n - before;
      if (step > 0) before -= int(route.chambers[step].size());
      if (w >= 0 && w < wafers) loaded.push_back({chamber(step, n), chamber(step + 1, n), true, w});
    }
  }
  // The robot starts lifting the first wafer, and runs empty from each place to the next pick.
  std::vector<PlannedLeg> out{{loaded.front().from, loaded.front().from, false, 0}};
  for (std::size_t i = 0; i < loaded.size(); ++i) {
    out.push_back(loaded[i]);
    if (i + 1 < loaded.size()) out.push_back({loaded[i].to, loaded[i + 1].from, false, 0});
  }
  return out;
}

int swap_rounds(const RouteSteps& route) {
  const bool odd_swaps = route.steps() % kBlades != 0;
  return std::lcm(rounds_of(route), odd_swaps ? int(kBlades) : 1);
}

std::vector<PlannedLeg> swap_period(const RouteSteps& route, int rounds) {
  const std::size_t k = route.steps();
  std::vector<PlannedLeg> out;
  std::size_t swaps = 0;
  for (int n = 0; n < rounds; ++n) {
    for (std::size_t i = 0; i < k; ++i) {
      const Station* here = chamber_of(route, i, n);
      const std::size_t picker = swaps++ % kBlades;
      // The wafer placed came from the step before (from the last, in the round before).
      const int placed = i > 0 ? entered_round(route, i - 1, n) : entered_round(route, k - 1, n - 1);
      out.push_back({here, here, true, placed, LegKind::kSwap, picker});
      // The last carry takes its wafer back to where the next round's first swap is.
      const Station* next = i + 1 < k ? chamber_of(route, i + 1, n) : chamber_of(route, 0, n + 1);
      out.push_back({here, next, true, entered_round(route, i, n), LegKind::kCarry, picker});
    }
  }
  return out;
}

namespace {

// A slot of the swap sequence: round n's swap at route entry i, what it picks and places in a lot.
struct LotSlot {
  const Station* station = nullptr;
  std::size_t picker = 0;
  std::optional<int> picks;
  std::optional<int> places;
};

LotSlot lot_slot(const RouteSteps& route, int n, std::size_t i, int wafers) {
  const std::size_t k = route.steps();
  const auto in_lot = [&](int w) { return w >= 0 && w < wafers ? std::optional(w) : std::nullopt; };
  LotSlot s;
  s.station = chamber_of(route, i, n);
  s.picker = (std::size_t(n) * k + i) % kBlades;  // the period's turns, slot by slot
  s.picks = in_lot(entered_round(route, i, n));
  s.places = in_lot(i > 0 ? entered_round(route, i - 1, n) : entered_round(route, k - 1, n - 1));
  return s;
}

}  // namespace

std::vector<PlannedLeg> swap_lot(const RouteSteps& route, int wafers) {
  const std::size_t k = route.steps();
  // The last wafer is back at the FOUP in the round after it has stayed in every step.
  int stays = 0;
  for (std::size_t j = 1; j < k; ++j) stays += int(route.chambers[j].size());
  std::vector<PlannedLeg> out;
  std::optional<LotSlot> before;
  for (int n = 0; n <= wafers + stays; ++n) {
    for (std::size_t i = 0; i < k; ++i) {
      const LotSlot s = lot_slot(route, n, i, wafers);
      if (!s.picks && !s.places) continue;
      if (before) {  // a carry takes the wafer picked before to this slot, which places it
        PlannedLeg move{before->station, s.station, false, 0, LegKind::kEmptyMove, 1 - s.picker};
        if (before->picks)
          move = {before->station, s.station, true, *before->picks, LegKind::kCarry, before->picker};
        out.push_back(move);
      }
      PlannedLeg swap{s.station,      s.station, true, s.places.value_or(s.picks.value_or(0)),
                      LegKind::kSwap, s.picker};
      swap.half = !s.places ? SwapHalf::kPick : !s.picks ? SwapHalf::kPlace : SwapHalf::kBoth;
      swap.picked = s.picks;
      out.push_back(swap);
      before = s;
    }
  }
  return out;
}

}  // namespace takt
