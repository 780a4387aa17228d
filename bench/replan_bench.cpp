// Speed of a three-axis replan with the wafer's slip margin on examples/move.toml: replanned at a
// fixed set of random instants (seed 1) to another station (r 450 mm, θ 1.2 rad, z 4 mm), under the
// move's own limits, or under drives 4 times stronger in acceleration and jerk, where every replan
// must lower the limits for the wafer. The
// example's own motion breaks its safety factor, and a state that already slips cannot be
// replanned, so its friction coefficient is raised until the plan keeps the factor everywhere (the
// motion is the example's, the wafer grips better). The mean over the instants, and each timed
// alone for the median and the worst. Run: build/bench/takt_bench --benchmark_filter=Replan
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "random_times.hpp"
#include "takt/coordinated/replan.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/spec/move_file.hpp"

namespace {

constexpr int kReplanInstants = 10000;
// The grip raised this far past what the plan needs, so that every state keeps the factor.
constexpr double kGripReserve = 1.05;

takt::Move gripping_example() {
  const std::string file = TAKT_BENCH_EXAMPLES "/move.toml";
  takt::MoveSpec spec = takt::parse_move_spec(takt::read_text_file(file), file);
  const double margin = takt::wafer_extremes(takt::Move(spec)).min_margin;
  spec.wafer.friction_coefficient *= kGripReserve * spec.wafer.safety_factor / margin;
  return takt::Move(spec);
}

void BM_Replan(benchmark::State& state) {
  const takt::Move move = gripping_example();
  const takt::PolarPoint target{{450.0, 1.2, 4.0}};
  const double stronger = double(state.range(0));
  takt::DriveLimits limits = move.limits();
  for (const takt::Axis a : takt::kAllAxes) {
    takt::MotionLimits& l = *limits[a];
    l = {l.velocity, l.acceleration * stronger, l.deceleration * stronger, l.jerk * stronger,
         l.decel_jerk * stronger};
  }
  const std::vector<double> at = takt::bench::random_times(move.duration(), kReplanInstants);
  double lowered = 0.0;
  for (auto _ : state) {
    for (const double t : at) lowered += takt::replan(move, t, target, limits).limit_factor < 1.0 ? 1.0 : 0.0;
  }
  state.SetItemsProcessed(state.iterations() * kReplanInstants);
  state.counters["lowered_share"] = lowered / double(state.iterations() * kReplanInstants);
  takt::bench::count_median_and_worst(
      state, at, [&](double t) { benchmark::DoNotOptimize(takt::replan(move, t, target, limits)); });
}
BENCHMARK(BM_Replan)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
