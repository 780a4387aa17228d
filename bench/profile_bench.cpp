// Speed of the profile core: evaluation in and out of order, time-optimal construction, exact peak
// jerk, whole-move sampling, a PVT export. Run: build/bench/takt_bench
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "random_times.hpp"
#include "takt/export/knot_placement.hpp"
#include "takt/metrics/ramp_extrema.hpp"
#include "takt/profile/compiled_ramp.hpp"
#include "takt/profile/profile.hpp"
#include "takt/profile/sampling.hpp"
#include "takt/profile/time_optimal.hpp"

namespace {

takt::Profile table9() {
  return takt::Profile(takt::BezierProfile(680.0, 748.9721, {5, 0.4554, {0.16, 0.24, 0.44}},
                                           takt::RampShape{3, 0.7890, {0.3972}}));
}

constexpr double kServoRate = 10000.0;  // [Hz]

using takt::bench::random_times;

// The servo ticks of the whole move at 10 kHz, k/10 kHz for k = 0 … ⌊T·10 kHz⌋: formed once, so that
// the in-order bench times at(t) alone, as the random one does with its table.
std::vector<double> tick_times(double duration) {
  std::vector<double> times;
  for (long long k = 0; double(k) <= duration * kServoRate; ++k) times.push_back(double(k) / kServoRate);
  return times;
}

// One at(t) per iteration, stepping through the move's ticks at 10 kHz with a warm start.
void BM_SequentialAt(benchmark::State& state) {
  const takt::Profile p = table9();
  const std::vector<double> times = tick_times(p.duration());
  takt::Profile::Hint hint;
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.at(times[k], hint));
    if (++k == times.size()) {
      k = 0;
      hint = {};
    }
  }
}
BENCHMARK(BM_SequentialAt);

// One at(t) per iteration at random times over the move.
void BM_RandomAt(benchmark::State& state) {
  const takt::Profile p = table9();
  const std::vector<double> times = random_times(p.duration());
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.at(times[k]));
    k = (k + 1) & (times.size() - 1);
  }
}
BENCHMARK(BM_RandomAt);

// Argument: the distance [mm]. 680 reaches every limit; 5 reaches neither velocity nor acceleration.
void BM_TimeOptimalConstruction(benchmark::State& state) {
  const takt::MotionLimits limits{800.0, 1709.0, 1689.0, 20000.0, 15000.0};
  double distance = double(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(distance);
    benchmark::DoNotOptimize(takt::time_optimal_profile(distance, limits));
  }
}
BENCHMARK(BM_TimeOptimalConstruction)->Arg(680)->Arg(5);

// The 680 mm time-optimal profile's at(t), stepping through its ticks at 10 kHz.
void BM_TimeOptimalSequentialAt(benchmark::State& state) {
  const takt::Profile p(takt::ProfileKind::kTimeOptimal,
                        takt::time_optimal_profile(680.0, {800.0, 1709.0, 1689.0, 20000.0, 15000.0}));
  const std::vector<double> times = tick_times(p.duration());
  takt::Profile::Hint hint;
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.at(times[k], hint));
    if (++k == times.size()) k = 0;
  }
}
BENCHMARK(BM_TimeOptimalSequentialAt);

void BM_QuinticPeakJerk(benchmark::State& state) {
  const takt::BezierRamp ramp({5, 0.4554, {0.16, 0.24, 0.44}}, 748.9721, "accel");
  for (auto _ : state) benchmark::DoNotOptimize(takt::ramp_peak_jerk(ramp));
}
BENCHMARK(BM_QuinticPeakJerk);

// The whole 1.53 s move at 10 kHz (15 302 states) per iteration, through for_each_sample.
void BM_SampleWholeMove(benchmark::State& state) {
  const takt::Profile p = table9();
  for (auto _ : state) {
    double sum = 0.0;
    takt::for_each_sample(p, kServoRate, [&](double, const takt::State& s) { sum += s.position; });
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(takt::sample_count(p, kServoRate)));
}
BENCHMARK(BM_SampleWholeMove)->Unit(benchmark::kMicrosecond);

}  // namespace
namespace {
// The same in-order walk without the hint: each call looks its piece up.
void BM_SequentialAtWithoutHint(benchmark::State& state) {
  const takt::Profile p = table9();
  const std::vector<double> times = tick_times(p.duration());
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.at(times[k]));
    if (++k == times.size()) k = 0;
  }
}
BENCHMARK(BM_SequentialAtWithoutHint);

// The in-order walk with each tick's time divided out in the loop, as a control loop without a
// table would form it: the division's cost on top of at(t).
void BM_SequentialAtDividedTicks(benchmark::State& state) {
  const takt::Profile p = table9();
  const long long n = static_cast<long long>(p.duration() * kServoRate);
  takt::Profile::Hint hint;
  long long k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.at(double(k) / kServoRate, hint));
    if (++k > n) {
      k = 0;
      hint = {};
    }
  }
}
BENCHMARK(BM_SequentialAtDividedTicks);
}  // namespace
namespace {
// A PVT table of the Table 9 profile at 1 µm: knot placement and its dense check (takt export's work).
void BM_ExportPvtTable9(benchmark::State& state) {
  const takt::KnotSource source = takt::knot_source(table9());
  for (auto _ : state)
    benchmark::DoNotOptimize(takt::place_knots(source, {takt::KnotInterpolation::kCubicHermite, 1e-3}));
}
BENCHMARK(BM_ExportPvtTable9)->Unit(benchmark::kMicrosecond);
}  // namespace
namespace {
// Compiling the Table 9 profile's two ramps to the tight bound (what constructing the profile adds).
void BM_CompileTable9(benchmark::State& state) {
  const takt::BezierRamp accel({5, 0.4554, {0.16, 0.24, 0.44}}, 748.9721, "accel");
  const takt::BezierRamp decel({3, 0.7890, {0.3972}}, 748.9721, "decel");
  for (auto _ : state) {
    benchmark::DoNotOptimize(takt::CompiledRamp::compile(accel));
    benchmark::DoNotOptimize(takt::CompiledRamp::compile(decel));
  }
}
BENCHMARK(BM_CompileTable9)->Unit(benchmark::kMicrosecond);

// The exact solver's at(t), the reference the compiled form replaces, at random times.
void BM_RandomExactAt(benchmark::State& state) {
  const takt::Profile p = table9();
  const std::vector<double> times = random_times(p.duration());
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.bezier()->exact_at(times[k]));
    k = (k + 1) & (times.size() - 1);
  }
}
BENCHMARK(BM_RandomExactAt);
}  // namespace
namespace {
// One compiled ramp's at(τ) alone, at random times over the ramp.
void BM_CompiledRampRandomAt(benchmark::State& state) {
  const takt::BezierRamp accel({5, 0.4554, {0.16, 0.24, 0.44}}, 748.9721, "accel");
  const takt::CompiledRamp ramp = *takt::CompiledRamp::compile(accel);
  const std::vector<double> times = random_times(accel.time());
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ramp.at(times[k]));
    k = (k + 1) & (times.size() - 1);
  }
}
BENCHMARK(BM_CompiledRampRandomAt);
}  // namespace
