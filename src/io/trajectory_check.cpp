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

namespace {

using Row = std::array<double, 5>;  // t, position, velocity, acceleration, jerk

// One pass over a trajectory file: each row parsed and checked against the one before, the limits
// and the sidecar; the first fault throws, naming the file and the line.
class TrajectoryChecker {
 public:
  TrajectoryChecker(const std::string& name, const std::optional<TrajectoryManifest>& manifest,
                    const TrajectoryLimits& limits)
      : name_(name), manifest_(manifest), limits_(limits) {}

  [[noreturn]] void fail(long long line, const std::string& why) const {
    throw InputError(name_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + why);
  }

  void check_header(std::istream& in) const {
    std::string line;
    if (!std::getline(in, line)) fail(1, "empty file (expected the header " + std::string(kHeader) + ")");
    if (line != kHeader)
      fail(1, "header must be " + std::string(kHeader) + " (got '" + line.substr(0, 80) + "')");
  }

  void check_rows(std::istream& in) {
    std::string line;
    while (std::getline(in, line)) {
      ++number_;
      // getline stops at the end of the file without a newline only on a last line cut short.
      if (in.eof()) fail(number_, "the last line has no newline: the file is cut short");
      const Row row = parse(line);
      check_sequence(result_.samples++, row);
      check_peaks(row);
      previous_ = row;
    }
    if (in.bad()) fail(0, "read failed");
  }

  TrajectoryCheck finish() {
    check_end();
    if (manifest_) check_against_manifest();
    return result_;
  }

 private:
  // Does the sidecar give boundary states (a motion that starts or ends moving)?
  [[nodiscard]] bool moving() const { return manifest_ && manifest_->start; }
  // The rates at one end: the sidecar's boundary state, or rest.
  [[nodiscard]] EndRates1D boundary(std::optional<EndRates1D> TrajectoryManifest::*end) const {
    return moving() ? *((*manifest_).*end) : EndRates1D{};
  }
  // A row's velocity and acceleration are `rates` to the rows' rounding (relative to the peaks).
  [[nodiscard]] bool at_rates(const Row& row, const EndRates1D& rates) const {
    const double v_scale = std::max({1.0, result_.peak_velocity, std::fabs(rates.velocity)});
    const double a_scale =
        std::max({1.0, result_.peak_acceleration, result_.peak_deceleration, std::fabs(rates.acceleration)});
    return std::fabs(row[2] - rates.velocity) <= kRelative * v_scale &&
           std::fabs(row[3] - rates.acceleration) <= kRelative * a_scale;
  }

  Row parse(const std::string& line) const {
    Row row{};
    const char* p = line.data();
    const char* end = p + line.size();
    for (std::size_t c = 0; c < row.size(); ++c) {
      const auto [next, error] = std::from_chars(p, end, row[c]);
      if (error != std::errc() || !std::isfinite(row[c])) {
        fail(number_, std::string("column ") + kColumns[c] + " is not a finite number");
      }
      p = next;
      if (c + 1 < row.size()) {
        if (p == end || *p != ',') fail(number_, "expected 5 comma-separated numbers");
        ++p;
      }
    }
    if (p != end) fail(number_, "expected 5 comma-separated numbers (extra text at the end)");
    return row;
  }

  // At rest at position 0 at the start (or at the sidecar's start state), time increasing (on the
  // sidecar's grid), position never going back (but for a motion with boundary states, which may).
  void check_sequence(long long k, const Row& row) const {
    const double t = row[0], x = row[1];
    if (k == 0) {
      if (t != 0.0) fail(number_, "the first row must be at t = 0");
      if (!moving() && (x != 0.0 || row[2] != 0.0 || row[3] != 0.0))
        fail(number_, "the move must start at rest at position 0");
      if (moving() && (x != 0.0 || !at_rates(row, *manifest_->start)))
        fail(number_,
             "the first row is not the sidecar's start state (position 0, its velocity and acceleration)");
    } else {
      if (!(t > previous_[0]))
        fail(number_,
             "time must increase (t = " + format_number(t) + " after " + format_number(previous_[0]) + ")");
      if (!moving() && x < previous_[1] - kRelative * std::max(1.0, std::fabs(x)))
        fail(number_, "position goes back");
    }
    if (!manifest_) return;
    const double grid = double(k) / manifest_->rate;
    const bool on_grid = std::fabs(t - grid) <= kRelative * std::max(1.0, t) / manifest_->rate;
    const bool last_step =
        t == manifest_->travel_time && t - previous_[0] <= (1.0 + kRelative) / manifest_->rate;
    if (!on_grid && !last_step) {
      fail(number_, "t = " + format_number(t) + " is off the sidecar's grid k/rate = " + format_number(grid));
    }
  }

  void over(double value, double limit, const char* what, const char* whose) const {
    if (!within(value, limit)) {
      fail(number_,
           std::string(what) + " " + format_number(value) + " exceeds " + whose + " " + format_number(limit));
    }
  }

  // The running peaks, and each row within the given limits and the sidecar's peaks.
  void check_peaks(const Row& row) {
    const double v = row[2], a = row[3], j = row[4], speed = std::fabs(v);
    result_.peak_velocity = std::max(result_.peak_velocity, speed);
    result_.peak_acceleration = std::max(result_.peak_acceleration, a);
    result_.peak_deceleration = std::max(result_.peak_deceleration, -a);
    result_.peak_jerk = std::max(result_.peak_jerk, std::fabs(j));
    if (!moving() && v < -kRelative * std::max(1.0, result_.peak_velocity))
      fail(number_, "velocity is negative");
    if (limits_.velocity) over(speed, *limits_.velocity, "velocity", "the limit");
    if (limits_.acceleration) over(a, *limits_.acceleration, "acceleration", "the limit");
    if (limits_.deceleration) over(-a, *limits_.deceleration, "deceleration", "the limit");
    if (limits_.jerk) over(std::fabs(j), *limits_.jerk, "|jerk|", "the limit");
    if (!manifest_) return;
    over(speed, manifest_->peak_velocity, "velocity", "the profile's peak");
    over(a, manifest_->peak_acceleration, "acceleration", "the profile's peak");
    over(-a, manifest_->peak_deceleration, "deceleration", "the profile's peak");
    if (manifest_->peak_jerk) over(std::fabs(j), *manifest_->peak_jerk, "|jerk|", "the profile's peak");
  }

  void check_end() {
    if (result_.samples < 2) fail(number_, "fewer than two rows: not a move");
    if (!at_rates(previous_, boundary(&TrajectoryManifest::target)))
      fail(number_, moving() ? "the last row is not the sidecar's target state (velocity, acceleration): the "
                               "file may be cut short"
                             : "the move must end at rest (velocity and acceleration 0): the file may be cut "
                               "short");
    result_.travel_time = previous_[0];
    result_.final_position = previous_[1];
    result_.checks.push_back("header, " + std::to_string(result_.samples) + " rows of 5 finite numbers");
    result_.checks.push_back("time from 0, strictly increasing");
    result_.checks.push_back(moving() ? "at the sidecar's boundary states at both ends"
                                      : "at rest at both ends, position never going back");
    if (limits_.velocity || limits_.acceleration || limits_.deceleration || limits_.jerk)
      result_.checks.push_back("within the given limits");
  }

  void check_against_manifest() {
    const TrajectoryManifest& m = *manifest_;
    if (result_.samples != m.samples) {
      fail(number_,
           std::to_string(result_.samples) + " rows, the sidecar states " + std::to_string(m.samples));
    }
    if (result_.final_position != m.final_position) {
      fail(number_, "final position " + format_number(result_.final_position) + ", the sidecar states " +
                        format_number(m.final_position));
    }
    if (std::fabs(result_.final_position - m.distance) > kRelative * std::max(1.0, std::fabs(m.distance))) {
      fail(number_, "final position " + format_number(result_.final_position) + " is not the distance " +
                        format_number(m.distance));
    }
    if (result_.travel_time != m.travel_time) {
      fail(number_, "ends at t = " + format_number(result_.travel_time) + ", the sidecar states " +
                        format_number(m.travel_time));
    }
    result_.checks.push_back(
        "sample count, grid k/rate, travel time and final position as the sidecar states");
    result_.checks.push_back("within the profile's exact peaks");
  }

  const std::string& name_;
  const std::optional<TrajectoryManifest>& manifest_;
  const TrajectoryLimits& limits_;
  TrajectoryCheck result_;
  Row previous_{};
  long long number_ = 1;  // the line last read
};

}  // namespace

TrajectoryCheck check_trajectory(std::istream& in, const std::string& name,
                                 const std::optional<TrajectoryManifest>& manifest,
                                 const TrajectoryLimits& limits) {
  TrajectoryChecker checker(name, manifest, limits);
  checker.check_header(in);
  checker.check_rows(in);
  return checker.finish();
}

}  // namespace takt
