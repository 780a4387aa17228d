#include "takt/export/move_csv.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "chunked_csv.hpp"
#include "takt/coordinated/motor_extremes.hpp"
#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/io/sha256.hpp"
#include "takt/io/trajectory_manifest.hpp"
#include "takt/profile/sampling.hpp"

namespace takt {
namespace {

// The row at time t of the motion's own clock, written at clock + t.
template <class Motion>
std::array<double, kMoveCsvColumns> row_of(const Motion& move, double t, double clock = 0.0) {
  const MoveState s = move.at(t);
  const State& r = s.axes[Axis::kR];
  const State& th = s.axes[Axis::kTheta];
  const State& z = s.axes[Axis::kZ];
  const double a = s.wafer.magnitude();
  const auto plain = [](double v) { return v == 0.0 ? 0.0 : v; };  // −0 is written 0
  const SlipCondition& w = move.wafer();
  const std::array<double, kMoveCsvColumns> values{
      clock + t,
      r.position,
      th.position,
      z.position,
      r.velocity,
      th.velocity,
      z.velocity,
      r.acceleration,
      th.acceleration,
      z.acceleration,
      r.position * std::cos(th.position),
      r.position * std::sin(th.position),
      a,
      slip_margin(w.friction_coefficient, w.gravity, z.acceleration, a)};
  std::array<double, kMoveCsvColumns> row{};
  for (std::size_t i = 0; i < kMoveCsvColumns; ++i) row[i] = plain(values[i]);
  return row;
}

template <class Motion>
void each_row(const Motion& move, double rate, std::string_view field, const MoveRowSink& f,
              double clock = 0.0) {
  const double duration = move.duration();
  const double rows = double(sample_count(duration, rate, field));  // the rows of a one-axis export
  if (rows > kMaxSamples) {
    throw InputError(std::string(field) + " " + format_number(rate) + " Hz would give " +
                     format_number(rows) + " rows for a " + format_number(duration) + " s move (at most " +
                     format_number(kMaxSamples) + ")");
  }
  for (long long k = 0;; ++k) {
    const double t = double(k) / rate;  // not accumulated: no drift over long moves
    if (!(t < duration)) break;
    f(row_of(move, t, clock));
  }
  f(row_of(move, duration, clock));
}

template <class Motion>
TrajectoryExport write_csv(const Motion& move, double rate, const std::filesystem::path& path,
                           const Kinematics* motors) {
  std::string header(kMoveCsvHeader);
  if (motors) header.append(",").append(kMotorCsvHeader);
  ChunkedCsv csv(path, std::move(header));
  double travel_time = 0.0, final_position = 0.0;
  each_row(move, rate, "--rate", [&](const std::array<double, kMoveCsvColumns>& values) {
    if (motors) {
      std::array<double, kMoveCsvColumns + kMotorCsvColumns> wide{};
      const std::array<double, kMotorCsvColumns> m = motor_row(*motors, move.at(values[0]));
      std::copy(values.begin(), values.end(), wide.begin());
      std::copy(m.begin(), m.end(), wide.begin() + kMoveCsvColumns);
      csv.add(wide);
    } else {
      csv.add(values);
    }
    travel_time = values[0];
    final_position = values[1];
  });
  TrajectoryExport written = csv.commit();
  written.travel_time = travel_time;
  written.final_position = final_position;
  return written;
}

}  // namespace

std::array<double, kMoveCsvColumns> move_row(const Move& move, double t) {
  return row_of(move, t);
}

std::array<double, kMoveCsvColumns> move_row(const Path& path, double t) {
  return row_of(path, t);
}

void for_each_move_row(const Move& move, double rate, std::string_view field, const MoveRowSink& f) {
  each_row(move, rate, field, f);
}

void for_each_move_row(const Path& path, double rate, std::string_view field, const MoveRowSink& f) {
  each_row(path, rate, field, f);
}

std::array<double, kMotorCsvColumns> motor_row(const Kinematics& kinematics, const MoveState& s) {
  const JointJets q = kinematics.motor_jets(polar_jets(s));
  std::array<double, kMotorCsvColumns> row{};
  for (std::size_t d = 0; d < 4; ++d) {
    row[2 * d] = q.first[d] == 0.0 ? 0.0 : q.first[d];  // −0 is written 0
    row[2 * d + 1] = q.second[d] == 0.0 ? 0.0 : q.second[d];
  }
  return row;
}

void for_each_stop_row(const PathStop& stop, double rate, std::string_view field, const MoveRowSink& f) {
  each_row(stop, rate, field, f, stop.requested_at());
}

TrajectoryExport write_stop_csv(const PathStop& stop, double rate, const std::filesystem::path& path) {
  ChunkedCsv csv(path, std::string(kMoveCsvHeader));
  each_row(
      stop, rate, "--rate", [&](const std::array<double, kMoveCsvColumns>& values) { csv.add(values); },
      stop.requested_at());
  TrajectoryExport written = csv.commit();
  written.travel_time = stop.duration();
  written.final_position = stop.at(stop.duration()).axes[Axis::kR].position;
  return written;
}

TrajectoryExport write_move_csv(const Move& move, double rate, const std::filesystem::path& path,
                                const Kinematics* motors) {
  return write_csv(move, rate, path, motors);
}

TrajectoryExport write_move_csv(const Path& motion, double rate, const std::filesystem::path& path,
                                const Kinematics* motors) {
  return write_csv(motion, rate, path, motors);
}

}  // namespace takt
