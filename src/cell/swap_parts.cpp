// The pieces of a swap's run that a swap's design and a lot's half swaps share (docs/method.md §22,
// §24).
#include "swap_parts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/profile/synchronization.hpp"
#include "transfer_parts.hpp"

namespace takt {

PathSegmentSpec time_optimal_segment(double from, double to, double start, const MotionLimits& limits) {
  return {to, start, limit_driven_profile(ProfileKind::kTimeOptimal, std::abs(to - from), limits), limits};
}

KeepOutCheck check_swap_keep_out(const Cell& cell, const SwapLeg& leg, const SwapRun& run) {
  const std::array<Path, kBlades> blade{Path(run.path.a), Path(run.path.b)};
  const double end = std::max(blade[0].duration(), blade[1].duration());
  std::vector<double> times;
  const auto ticks = (long long)std::ceil(end * cell.arm.rate);
  for (long long k = 0; k <= ticks; ++k) times.push_back(std::min(end, double(k) / cell.arm.rate));
  for (const Path& p : blade) {
    for (const Axis ax : kAllAxes) {
      for (const AxisMotion& m : p.segments(ax))
        times.insert(times.end(), {m.start_time, std::min(end, m.start_time + m.profile.duration())});
    }
  }
  std::sort(times.begin(), times.end());
  KeepOutCheck out;
  out.min_radius = cell.home_radius;
  const auto fail = [&](const std::string& why, double t) {
    if (out.ok) out.violation = why + " at t = " + format_number(t) + " s";
    out.ok = false;
  };
  const auto in_stroke = [&](double t) {
    return std::any_of(run.strokes.begin(), run.strokes.end(), [&](const auto& s) {
      return t >= s.first - kSwapTolerance && t <= s.second + kSwapTolerance;
    });
  };
  const double clearance = leg.station.clearance + kSwapTolerance;
  std::array<double, kBlades> last_r{cell.home_radius, cell.home_radius};
  double last_theta = blade[0].axis_at(Axis::kTheta, 0.0).position;
  double last_z = blade[0].axis_at(Axis::kZ, 0.0).position;
  for (const double t : times) {
    const std::array<double, kBlades> r{blade[0].axis_at(Axis::kR, t).position,
                                        blade[1].axis_at(Axis::kR, t).position};
    const double theta = blade[0].axis_at(Axis::kTheta, t).position;
    const double z = blade[0].axis_at(Axis::kZ, t).position;
    out.min_radius = std::min({out.min_radius, r[0], r[1]});
    if (std::min(r[0], r[1]) < cell.home_radius - kSwapTolerance) fail("a blade below robot.home_radius", t);
    if (r[0] > clearance && r[1] > clearance)
      fail("both blades beyond the clearance of " + leg.station.name, t);
    for (std::size_t i = 0; i < kBlades; ++i) {
      const double reach = std::max(r[i], last_r[i]);
      if (theta != last_theta) {
        for (const Station& s : cell.stations) {
          if (reach > s.clearance + kSwapTolerance &&
              angle_sweeps(last_theta + cell.blades[i].angle, theta + cell.blades[i].angle, s.theta))
            fail("blade " + cell.blades[i].name + " passes " + s.name + " beyond its clearance", t);
        }
      }
      if (std::abs(z - last_z) > kSwapTolerance && reach > clearance && !in_stroke(t))
        fail("z moves with blade " + cell.blades[i].name + " in " + leg.station.name, t);
    }
    last_r = r;
    last_theta = theta;
    last_z = z;
  }
  return out;
}

void check_swap_run(const Cell& cell, const SwapLeg& leg, SwapRun& run) {
  const std::array<const PathSpec*, kBlades> paths{&run.path.a, &run.path.b};
  for (std::size_t i = 0; i < kBlades; ++i) {
    const auto [from, until] = run.carried[i];
    if (until <= from) {  // a half swap's idle blade carries nothing
      run.min_slip_margin[i] = std::numeric_limits<double>::infinity();
      run.peak_wafer_acceleration[i] = 0.0;
      continue;
    }
    const WaferExtremes e = wafer_extremes(Path(path_part(*paths[i], from, until)));
    run.min_slip_margin[i] = e.min_margin;
    run.peak_wafer_acceleration[i] = e.peak_acceleration;
  }
  run.keep_out = check_swap_keep_out(cell, leg, run);
  const PathSpec in = path_part(run.path.a, 0.0, run.strokes[0].first);
  run.a_enters = clearance_crossings(Path(in), leg.pick_in, cell.arm.rate).enters_to.value_or(0.0);
}

}  // namespace takt
