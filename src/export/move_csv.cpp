#include "takt/export/move_csv.hpp"

#include <cmath>
#include <string>

#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/io/sha256.hpp"
#include "takt/io/trajectory_manifest.hpp"
#include "takt/profile/sampling.hpp"

namespace takt {
namespace {

// Rows are written in chunks of this many, so that a long move never sits whole in memory.
constexpr int kRowsPerChunk = 256;

template <class Motion>
std::array<double, kMoveCsvColumns> row_of(const Motion& move, double t) {
  const MoveState s = move.at(t);
  const State& r = s.axes[Axis::kR];
  const State& th = s.axes[Axis::kTheta];
  const State& z = s.axes[Axis::kZ];
  const double a = s.wafer.magnitude();
  const auto plain = [](double v) { return v == 0.0 ? 0.0 : v; };  // −0 is written 0
  const SlipCondition& w = move.wafer();
  const std::array<double, kMoveCsvColumns> values{
      t,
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
void each_row(const Motion& move, double rate, std::string_view field, const MoveRowSink& f) {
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
    f(row_of(move, t));
  }
  f(row_of(move, duration));
}

template <class Motion>
TrajectoryExport write_csv(const Motion& move, double rate, const std::filesystem::path& path) {
  std::string chunk(kMoveCsvHeader);
  chunk += '\n';
  AtomicFile file(path, "--out");
  Sha256 sha;
  TrajectoryExport written;
  int in_chunk = 0;
  const auto flush = [&] {
    sha.update(chunk);
    file.write(chunk);
    chunk.clear();
    in_chunk = 0;
  };
  each_row(move, rate, "--rate", [&](const std::array<double, kMoveCsvColumns>& values) {
    append_csv_row(chunk, values);
    ++written.samples;
    written.travel_time = values[0];
    written.final_position = values[1];
    if (++in_chunk == kRowsPerChunk) flush();
  });
  flush();
  file.commit();
  written.sha256 = sha.hex_digest();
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

TrajectoryExport write_move_csv(const Move& move, double rate, const std::filesystem::path& path) {
  return write_csv(move, rate, path);
}

TrajectoryExport write_move_csv(const Path& motion, double rate, const std::filesystem::path& path) {
  return write_csv(motion, rate, path);
}

}  // namespace takt
