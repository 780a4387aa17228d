// Simulation speed: the Table 5 cubic Bezier on the built-in robot at 10 kHz, move and observation
// window with its noisy repeats. Counter "realtime": simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include "takt/profile/bezier_profile.hpp"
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

}  // namespace
