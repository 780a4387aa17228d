#include "takt/export/controller_program.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "takt/error.hpp"

namespace takt {
namespace {

constexpr double kMillisecondsPerSecond = 1000.0;
// A segment's time in whole units of `unit` [s] (samples, milliseconds).
long long whole(double duration, double unit, const std::string& what) {
  const std::optional<long long> n = whole_periods(duration, unit);
  if (!n)
    throw InputError("--period: a segment of " + format_number(duration / unit) + " " + what +
                     " is not a whole number");
  return *n;
}

std::string comment_lines(std::string_view comment, std::string_view mark) {
  std::string out;
  std::size_t start = 0;
  while (start <= comment.size()) {
    const std::size_t end = std::min(comment.find('\n', start), comment.size());
    out += std::string(mark) + " " + std::string(comment.substr(start, end - start)) + "\n";
    start = end + 1;
  }
  return out;
}

std::string fixed(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.4f", value);
  return buffer;
}

}  // namespace

std::string galil_program(const KnotFile& file, std::span<const ControllerAxis> axes,
                          std::string_view comment) {
  const KnotTable& t = file.table;
  const long long segments = (long long)t.knots() - 1;
  if (segments + 1 > kGalilBufferSegments)
    throw InputError("--tolerance: the galil program needs " + std::to_string(segments) +
                     " PV segments per axis plus the closing one, and a PV buffer holds " +
                     std::to_string(kGalilBufferSegments) + " (raise --tolerance)");
  std::string out = comment_lines(comment, "'") + "#TAKT\n";
  std::string letters;
  for (std::size_t l = 0; l < t.lanes.size(); ++l) {
    const ControllerAxis& axis = axes[l];
    letters += axis.letter;
    long long previous = std::llround(t.lanes[l][0].position * axis.counts_per_unit);
    for (std::size_t i = 1; i < t.knots(); ++i) {
      const long long samples = whole(t.times[i] - t.times[i - 1], 1.0 / kGalilSamplesPerSecond, "samples");
      if (samples < kGalilShortestSegment || samples > kGalilLongestSegment || samples % 2 != 0)
        throw InputError("--period: a galil segment of " + std::to_string(samples) +
                         " samples is outside the even 2 to 2048 takt writes");
      const long long counts = std::llround(t.lanes[l][i].position * axis.counts_per_unit);
      const long long speed = std::llround(t.lanes[l][i].velocity * axis.counts_per_unit);
      out += "PV" + axis.letter + "=" + std::to_string(counts - previous) + "," + std::to_string(speed) +
             "," + std::to_string(samples) + "\n";
      previous = counts;
    }
    out += "PV" + axis.letter + "=0,0,0\n";
  }
  return out + "BT" + letters + "\nEN\n";
}

std::string pmac_program(const KnotFile& file, std::span<const ControllerAxis> axes,
                         std::string_view comment) {
  const KnotTable& t = file.table;
  std::string out = comment_lines(comment, ";") + "CLOSE\nOPEN PROG 1 CLEAR\nABS\n";
  long long segment_ms = -1;
  for (std::size_t i = 1; i < t.knots(); ++i) {
    const long long ms = whole(t.times[i] - t.times[i - 1], 1.0 / kMillisecondsPerSecond, "ms");
    if (ms < 1 || ms > kPmacLongestSegmentMs)
      throw InputError("--period: a pmac segment of " + std::to_string(ms) + " ms is outside 1 to " +
                       std::to_string(kPmacLongestSegmentMs) + " ms");
    if (ms != segment_ms) out += "PVT" + std::to_string(ms) + "\n";
    segment_ms = ms;
    for (std::size_t l = 0; l < t.lanes.size(); ++l) {
      const State& s = t.lanes[l][i];
      out += (l ? " " : "") + axes[l].letter + fixed(s.position * axes[l].counts_per_unit) + ":" +
             fixed(s.velocity * axes[l].counts_per_unit);
    }
    out += "\n";
  }
  return out + "CLOSE\n";
}

}  // namespace takt
