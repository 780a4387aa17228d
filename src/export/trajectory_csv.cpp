#include "takt/export/trajectory_csv.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/sha256.hpp"
#include "takt/profile/sampling.hpp"

namespace takt {
namespace {

// Longest text put() writes for one number (fixed notation spans 1e-5 … 1e15 at 17 digits).
constexpr int kMaxNumberText = 32;

char* put(char* out, double value, char end) {
  // Shortest text that reads back exactly, in plain decimals where that stays short; −0 is written 0.
  if (value == 0.0) value = 0.0;
  const double magnitude = std::abs(value);
  const auto format = (magnitude >= 1e-5 && magnitude < 1e15) || magnitude == 0.0
                          ? std::chars_format::fixed
                          : std::chars_format::general;
  out = std::to_chars(out, out + kMaxNumberText, value, format).ptr;
  *out++ = end;
  return out;
}

char* put_row(char* out, double t, const State& s) {
  out = put(out, t, ',');
  out = put(out, s.position, ',');
  out = put(out, s.velocity, ',');
  out = put(out, s.acceleration, ',');
  return put(out, s.jerk, '\n');
}

}  // namespace

TrajectoryExport write_trajectory_csv(const Profile& profile, double rate,
                                      const std::filesystem::path& path) {
  const auto rows = double(sample_count(profile, rate, "--rate"));
  if (rows > kMaxSamples) {
    throw InputError("--rate " + format_number(rate) + " Hz would write " + format_number(rows) +
                     " rows for a " + format_number(profile.duration()) + " s move (at most " +
                     format_number(kMaxSamples) + ")");
  }
  AtomicFile file(path, "--out");
  Sha256 sha;
  TrajectoryExport written;
  const auto write = [&](std::string_view bytes) {
    sha.update(bytes);
    file.write(bytes);
  };
  write("t,position,velocity,acceleration,jerk\n");
  constexpr int kRowsPerChunk = 256;
  char buffer[kRowsPerChunk * 5 * (kMaxNumberText + 1)];
  char* out = buffer;
  int in_chunk = 0;
  for_each_sample(profile, rate, [&](double t, const State& s) {
    out = put_row(out, t, s);
    ++written.samples;
    written.travel_time = t;
    written.final_position = s.position;
    if (++in_chunk == kRowsPerChunk) {
      write({buffer, size_t(out - buffer)});
      out = buffer;
      in_chunk = 0;
    }
  });
  write({buffer, size_t(out - buffer)});
  file.commit();
  written.sha256 = sha.hex_digest();
  return written;
}

}  // namespace takt
