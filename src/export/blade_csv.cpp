#include "takt/export/blade_csv.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "chunked_csv.hpp"
#include "takt/physics/wafer_acceleration.hpp"
#include "takt/profile/sampling.hpp"

namespace takt {
namespace {

bool carries(const std::vector<std::pair<double, double>>& spans, double t) {
  return std::any_of(spans.begin(), spans.end(),
                     [&](const auto& s) { return t >= s.first && t <= s.second; });
}

}  // namespace

std::array<double, kBladeCsvColumns> blade_row(const Path& a, const Path& b, const BladeSpans& carried,
                                               double t) {
  const MoveState sa = a.at(t), sb = b.at(t);
  const State& ra = sa.axes[Axis::kR];
  const State& rb = sb.axes[Axis::kR];
  const State& th = sa.axes[Axis::kTheta];
  const State& z = sa.axes[Axis::kZ];
  const SlipCondition& w = a.wafer();
  std::array<double, 2> acceleration{}, margin{};
  for (std::size_t i = 0; i < 2; ++i) {
    const MoveState& s = i == 0 ? sa : sb;
    acceleration[i] = carries(carried[i], t) ? s.wafer.magnitude() : 0.0;
    margin[i] = carries(carried[i], t)
                    ? slip_margin(w.friction_coefficient, w.gravity, z.acceleration, acceleration[i])
                    : std::numeric_limits<double>::infinity();
  }
  const std::array<double, kBladeCsvColumns> values{t,
                                                    ra.position,
                                                    rb.position,
                                                    th.position,
                                                    z.position,
                                                    ra.velocity,
                                                    rb.velocity,
                                                    th.velocity,
                                                    z.velocity,
                                                    ra.acceleration,
                                                    rb.acceleration,
                                                    th.acceleration,
                                                    z.acceleration,
                                                    acceleration[0],
                                                    acceleration[1],
                                                    margin[0],
                                                    margin[1]};
  std::array<double, kBladeCsvColumns> row{};
  for (std::size_t i = 0; i < kBladeCsvColumns; ++i) row[i] = values[i] == 0.0 ? 0.0 : values[i];
  return row;
}

TrajectoryExport write_blade_csv(const Path& a, const Path& b, const BladeSpans& carried, double rate,
                                 const std::filesystem::path& path) {
  const double duration = std::max(a.duration(), b.duration());
  (void)sample_count(duration, rate, "--rate");  // refuses a rate that gives too many rows
  ChunkedCsv csv(path, std::string(kBladeCsvHeader));
  double last = 0.0;
  const auto row = [&](double t) {
    csv.add(blade_row(a, b, carried, t));
    last = t;
  };
  for (long long k = 0;; ++k) {
    const double t = double(k) / rate;
    if (!(t < duration)) break;
    row(t);
  }
  row(duration);
  TrajectoryExport written = csv.commit();
  written.travel_time = last;
  return written;
}

}  // namespace takt
