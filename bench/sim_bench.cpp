// Simulation speed: the Table 5 cubic Bezier on the built-in robot at 10 kHz, move and observation
// window with its noisy repeats. Counter "realtime": simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include "takt/profile/bezier_profile.hpp"
#include "takt/sim/settling_model.hpp"
#include "takt/sim/simulation.hpp"

namespace {

void BM_SimulateDefaultRobot(benchmark::State& state) {
  const takt::Profile p(takt::BezierProfile(680.0, 647.8219, {3, 1.0469, {0.4032}}));
  const takt::RobotModel robot = takt::default_robot();
  for (auto _ : state) benchmark::DoNotOptimize(takt::simulate(p, robot).residual_peak);
  const double simulated = p.duration() + robot.settling.window;
  state.counters["realtime"] =
      benchmark::Counter(simulated * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateDefaultRobot)->Unit(benchmark::kMillisecond);

// The settling model of a torque-driven mode (a 4-state servo and arm, the calibration's costliest
// family): building it, and predicting one move from its sampled command.
takt::RobotModel torque_driven_robot() {
  takt::RobotModel robot = takt::default_robot();
  robot.modes[0].inertia_ratio = 1.0;
  return robot;
}

void BM_SettlingModelConstruction(benchmark::State& state) {
  const takt::RobotModel robot = torque_driven_robot();
  for (auto _ : state) benchmark::DoNotOptimize(takt::SettlingModel(robot).shortest_period());
}
BENCHMARK(BM_SettlingModelConstruction)->Unit(benchmark::kMicrosecond);

void BM_SettlingModelPredictSamples(benchmark::State& state) {
  const takt::Profile p(takt::BezierProfile(680.0, 647.8219, {3, 1.0469, {0.4032}}));
  const takt::RobotModel robot = torque_driven_robot();
  const takt::SettlingModel model(robot);
  const takt::CommandSamples samples = takt::command_samples(p, 0.5 * model.shortest_period());
  for (auto _ : state) benchmark::DoNotOptimize(model.predict(samples).envelope_settling);
}
BENCHMARK(BM_SettlingModelPredictSamples)->Unit(benchmark::kMicrosecond);
}  // namespace
