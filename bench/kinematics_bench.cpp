// Speed of the arm's kinematics (examples/cell_frogleg.toml's frog-leg): the motors' jets of the
// hand's state at one instant, and the motors' exact peaks of a transfer (examples/cell.toml's
// foup → chamber travel, designed quickly). Run: build/bench/takt_bench --benchmark_filter=Kinematics
#include <benchmark/benchmark.h>

#include <numbers>

#include "takt/cell/transfer_design.hpp"
#include "takt/coordinated/motor_extremes.hpp"
#include "takt/kinematics/arm_kinematics.hpp"
#include "takt/spec/cell_file.hpp"

namespace {

const takt::Kinematics& frog_leg() {
  static const takt::Kinematics k(takt::KinematicsKind::kFrogLeg,
                                  {.upper_arm = 320.0, .forearm = 320.0, .hand = 100.0, .fold_limit = 0.1});
  return k;
}

void BM_KinematicsMotorJets(benchmark::State& state) {
  const takt::Kinematics& k = frog_leg();
  double r = 250.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(k.motor_jets({{r, 500.0, -2000.0, 30000.0}, {1.0, 2.0, -6.0, 80.0}}));
    r = r > 700.0 ? 250.0 : r + 0.37;
  }
}
BENCHMARK(BM_KinematicsMotorJets);

void BM_KinematicsTransferMotorPeaks(benchmark::State& state) {
  static const takt::Path travel = [] {
    const takt::Cell cell = takt::default_cell();
    const takt::TransferLeg leg =
        takt::plan_leg(cell, cell.stations[0], cell.stations[2], true, std::nullopt, "to");
    const takt::TransferDesign d =
        takt::design_transfer(cell, leg, {.population = 12, .generations = 20, .seed = 1, .threads = 2});
    return takt::Path(takt::travel_of(d.designed, leg));
  }();
  for (auto _ : state) benchmark::DoNotOptimize(takt::motor_extremes(travel, frog_leg()));
}
BENCHMARK(BM_KinematicsTransferMotorPeaks)->Unit(benchmark::kMicrosecond);

}  // namespace
