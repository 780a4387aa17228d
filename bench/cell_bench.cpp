// Speed of the cell's parts on examples/cell.toml's foup → chamber transfer: a path's state at t, one
// run of the designed travel on the exact per-step arm and on the search's fast model, and one search
// evaluation's settling bound. Run: build/bench/takt_bench --benchmark_filter=Cell
#include <benchmark/benchmark.h>

#include "takt/cell/transfer_design.hpp"
#include "takt/sim/arm_simulation.hpp"
#include "takt/spec/cell_file.hpp"

namespace {

struct Designed {
  takt::Cell cell;
  takt::Path travel;
  double travel_time = 0.0;
};

// One quick design, shared by every benchmark of this file.
const Designed& designed() {
  static const Designed d = [] {
    const takt::Cell cell = takt::default_cell();
    const takt::TransferLeg leg =
        takt::plan_leg(cell, cell.stations[0], cell.stations[2], true, std::nullopt, "to");
    const takt::TransferDesign design =
        takt::design_transfer(cell, leg, {.population = 12, .generations = 20, .seed = 1, .threads = 2});
    return Designed{cell, takt::Path(takt::travel_of(design.designed, leg)), design.designed.travel_time};
  }();
  return d;
}

void BM_CellPathAt(benchmark::State& state) {
  const Designed& d = designed();
  double t = 0.0;
  const double dt = d.travel.duration() / 4093.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d.travel.at(t));
    t = t + dt > d.travel.duration() ? 0.0 : t + dt;
  }
}
BENCHMARK(BM_CellPathAt);

void BM_CellArmRunPerStep(benchmark::State& state) {
  const Designed& d = designed();
  const takt::ArmDynamics arm(d.cell.arm, d.cell.arm.rate, takt::FrequencyModel::kPerStep, d.cell.home_radius,
                              700.0);
  for (auto _ : state) benchmark::DoNotOptimize(takt::simulate_arm(d.travel, arm, d.travel_time));
}
BENCHMARK(BM_CellArmRunPerStep)->Unit(benchmark::kMillisecond);

void BM_CellSettlingBoundFast(benchmark::State& state) {
  const Designed& d = designed();
  const takt::ArmDynamics arm(d.cell.arm, 1000.0, takt::FrequencyModel::kTabulated, d.cell.home_radius,
                              700.0);
  for (auto _ : state) benchmark::DoNotOptimize(takt::settling_bound(d.travel, arm, d.travel_time, 0.4));
}
BENCHMARK(BM_CellSettlingBoundFast)->Unit(benchmark::kMicrosecond);

}  // namespace
