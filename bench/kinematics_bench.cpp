// Speed of the arm's kinematics (examples/cell_frogleg.toml's frog-leg): the motors' jets of the
// hand's state at one instant, the motors' exact peaks of a transfer (examples/cell.toml's
// foup → chamber travel, designed quickly), the time scale a search asks of each candidate, and the
// travel's time-optimal traversal. Run: build/bench/takt_bench --benchmark_filter=Kinematics
#include <benchmark/benchmark.h>

#include <numbers>

#include "takt/cell/motor_check.hpp"
#include "takt/cell/path_lower_bound.hpp"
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

// The polar cell's foup → chamber travel, designed quickly: a transfer's motion.
const takt::Path& polar_travel() {
  static const takt::Path travel = [] {
    const takt::Cell cell = takt::default_cell();
    const takt::TransferLeg leg =
        takt::plan_leg(cell, cell.stations[0], cell.stations[2], true, std::nullopt, "to");
    const takt::TransferDesign d =
        takt::design_transfer(cell, leg, {.population = 12, .generations = 20, .seed = 1, .threads = 2});
    return takt::Path(takt::travel_of(d.designed, leg));
  }();
  return travel;
}

void BM_KinematicsTransferMotorPeaks(benchmark::State& state) {
  const takt::Path& travel = polar_travel();
  for (auto _ : state) benchmark::DoNotOptimize(takt::motor_extremes(travel, frog_leg()));
}
BENCHMARK(BM_KinematicsTransferMotorPeaks)->Unit(benchmark::kMicrosecond);

// The polar cell's stations on the frog-leg, its motors at examples/cell_frogleg.toml's limits.
takt::Cell frog_leg_cell() {
  takt::Cell cell = takt::default_cell();
  cell.kinematics = frog_leg();
  const takt::MotionLimits motor{2.0, 12.0, 12.0, 200.0, 200.0};
  cell.motor_limits = {motor, motor};
  return cell;
}

// What the design asks of each candidate on the frog-leg: the least slow-down that keeps the motors.
void BM_KinematicsTransferMotorTimeScale(benchmark::State& state) {
  const takt::Path& travel = polar_travel();
  const takt::Cell cell = frog_leg_cell();
  for (auto _ : state) benchmark::DoNotOptimize(takt::motor_time_scale(travel, cell));
}
BENCHMARK(BM_KinematicsTransferMotorTimeScale)->Unit(benchmark::kMicrosecond);

// The travel's time-optimal traversal on the frog-leg's motors, loaded, to 0.1 %.
void BM_KinematicsTransferPathBound(benchmark::State& state) {
  const takt::Path& travel = polar_travel();
  const takt::Cell cell = frog_leg_cell();
  for (auto _ : state) benchmark::DoNotOptimize(takt::path_lower_bound(travel, cell, true));
}
BENCHMARK(BM_KinematicsTransferPathBound)->Unit(benchmark::kMillisecond);

}  // namespace
