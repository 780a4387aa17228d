#include "takt/io/trajectory_check.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>

#include "takt/error.hpp"
#include "takt/io/sha256.hpp"

namespace takt {
namespace {

constexpr std::string_view kHeader = "t,position,velocity,acceleration,jerk";
constexpr std::array<const char*, 5> kColumns = {"t", "position", "velocity", "acceleration", "jerk"};
// Rows are the exact samples written to round-trip; the slack covers the profile's own rounding only.
constexpr double kRelative = 1e-9;

bool within(double value, double limit) {
  return value <= limit + kRelative * std::max(1.0, std::fabs(limit));
}

}  // namespace

TrajectoryCheck check_trajectory_csv(const std::filesystem::path& csv,
                                     const std::optional<TrajectoryManifest>& manifest,
                                     const TrajectoryLimits& limits) {
  const std::string name = csv.string();
  if (manifest) {
    if (manifest->file != csv.filename().string()) {
      throw InputError(name + ": the sidecar describes \"" + manifest->file + "\", not this file");
    }
    if (sha256_of_file(csv) != manifest->sha256) {
      throw InputError(name +
                       ": sha256 differs from the sidecar's: the file was changed or cut short after export");
    }
  }
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open the file for reading");
  TrajectoryCheck result = check_trajectory(in, name, manifest, limits);
  if (manifest) result.checks.insert(result.checks.begin(), "sha256 matches the sidecar");
  return result;
}

TrajectoryCheck check_trajectory(std::istream& in, const std::string& name,
                                 const std::optional<TrajectoryManifest>& manifest,
                                 const TrajectoryLimits& limits) {
  const auto fail = [&](long long line, const std::string& why) -> void {
    throw InputError(name + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + why);
  };
  TrajectoryCheck result;
  std::string line;
  if (!std::getline(in, line)) fail(1, "empty file (expected the header " + std::string(kHeader) + ")");
  if (line != kHeader)
    fail(1, "header must be " + std::string(kHeader) + " (got '" + line.substr(0, 80) + "')");
  std::array<double, 5> row{}, previous{};
  long long number = 1;
  while (std::getline(in, line)) {
    ++number;
    // getline stops at the end of the file without a newline only on a last line cut short.
    if (in.eof()) fail(number, "the last line has no newline: the file is cut short");
    const char* p = line.data();
    const char* end = p + line.size();
    for (std::size_t c = 0; c < 5; ++c) {
      const auto [next, error] = std::from_chars(p, end, row[c]);
      if (error != std::errc() || !std::isfinite(row[c])) {
        fail(number, std::string("column ") + kColumns[c] + " is not a finite number");
      }
      p = next;
      if (c < 4) {
        if (p == end || *p != ',') fail(number, "expected 5 comma-separated numbers");
        ++p;
      }
    }
    if (p != end) fail(number, "expected 5 comma-separated numbers (extra text at the end)");
    const long long k = result.samples++;
    const double t = row[0], x = row[1], v = row[2], a = row[3], j = row[4];
    if (k == 0) {
      if (t != 0.0) fail(number, "the first row must be at t = 0");
      if (x != 0.0 || v != 0.0 || a != 0.0) fail(number, "the move must start at rest at position 0");
    } else {
      if (!(t > previous[0]))
        fail(number,
             "time must increase (t = " + format_number(t) + " after " + format_number(previous[0]) + ")");
      if (x < previous[1] - kRelative * std::max(1.0, std::fabs(x))) fail(number, "position goes back");
    }
    if (manifest) {
      const double grid = double(k) / manifest->rate;
      const bool on_grid = std::fabs(t - grid) <= kRelative * std::max(1.0, t) / manifest->rate;
      const bool last_step =
          t == manifest->travel_time && t - previous[0] <= (1.0 + kRelative) / manifest->rate;
      if (!on_grid && !last_step) {
        fail(number,
             "t = " + format_number(t) + " is off the sidecar's grid k/rate = " + format_number(grid));
      }
    }
    result.peak_velocity = std::max(result.peak_velocity, v);
    result.peak_acceleration = std::max(result.peak_acceleration, a);
    result.peak_deceleration = std::max(result.peak_deceleration, -a);
    result.peak_jerk = std::max(result.peak_jerk, std::fabs(j));
    if (v < -kRelative * std::max(1.0, result.peak_velocity)) fail(number, "velocity is negative");
    const auto over = [&](double value, double limit, const char* what, const char* whose) {
      if (!within(value, limit)) {
        fail(number, std::string(what) + " " + format_number(value) + " exceeds " + whose + " " +
                         format_number(limit));
      }
    };
    if (limits.velocity) over(v, *limits.velocity, "velocity", "the limit");
    if (limits.acceleration) over(a, *limits.acceleration, "acceleration", "the limit");
    if (limits.deceleration) over(-a, *limits.deceleration, "deceleration", "the limit");
    if (limits.jerk) over(std::fabs(j), *limits.jerk, "|jerk|", "the limit");
    if (manifest) {
      over(v, manifest->peak_velocity, "velocity", "the profile's peak");
      over(a, manifest->peak_acceleration, "acceleration", "the profile's peak");
      over(-a, manifest->peak_deceleration, "deceleration", "the profile's peak");
      if (manifest->peak_jerk) over(std::fabs(j), *manifest->peak_jerk, "|jerk|", "the profile's peak");
    }
    previous = row;
  }
  if (in.bad()) fail(0, "read failed");
  if (result.samples < 2) fail(number, "fewer than two rows: not a move");
  const double scale = std::max(1.0, result.peak_velocity);
  if (std::fabs(previous[2]) > kRelative * scale ||
      std::fabs(previous[3]) > kRelative * std::max(1.0, result.peak_acceleration))
    fail(number, "the move must end at rest (velocity and acceleration 0): the file may be cut short");
  result.travel_time = previous[0];
  result.final_position = previous[1];
  result.checks.push_back("header, " + std::to_string(result.samples) + " rows of 5 finite numbers");
  result.checks.push_back("time from 0, strictly increasing");
  result.checks.push_back("at rest at both ends, position never going back");
  if (limits.velocity || limits.acceleration || limits.deceleration || limits.jerk)
    result.checks.push_back("within the given limits");
  if (manifest) {
    if (result.samples != manifest->samples) {
      fail(number,
           std::to_string(result.samples) + " rows, the sidecar states " + std::to_string(manifest->samples));
    }
    if (result.final_position != manifest->final_position) {
      fail(number, "final position " + format_number(result.final_position) + ", the sidecar states " +
                       format_number(manifest->final_position));
    }
    if (std::fabs(result.final_position - manifest->distance) >
        kRelative * std::max(1.0, manifest->distance)) {
      fail(number, "final position " + format_number(result.final_position) + " is not the distance " +
                       format_number(manifest->distance));
    }
    if (result.travel_time != manifest->travel_time) {
      fail(number, "ends at t = " + format_number(result.travel_time) + ", the sidecar states " +
                       format_number(manifest->travel_time));
    }
    result.checks.push_back(
        "sample count, grid k/rate, travel time and final position as the sidecar states");
    result.checks.push_back("within the profile's exact peaks");
  }
  return result;
}

}  // namespace takt
