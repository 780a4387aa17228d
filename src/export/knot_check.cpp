#include "takt/export/knot_check.hpp"

#include <algorithm>
#include <cmath>

#include "takt/error.hpp"
#include "takt/io/sha256.hpp"
#include "takt/io/toml_reader.hpp"

namespace takt {
namespace {

// Rounding allowed when comparing what the file does with what its sidecar states.
constexpr double kRelativeSlack = 1e-9;
// A velocity this small against the peak is at rest (knots at the ends are written exactly 0).
constexpr double kRestShare = 1e-12;

double slack(double scale) {
  return kRelativeSlack * std::max(1.0, std::abs(scale));
}

class Checker {
 public:
  Checker(std::string name, const KnotFile& file) : name_(std::move(name)), file_(file) {}

  KnotCheck run(const std::optional<KnotManifest>& manifest, const TrajectoryLimits& limits) {
    const KnotTable& t = file_.table;
    out_.interpolation = t.interpolation;
    out_.knots = (long long)t.knots();
    check_times();
    out_.travel_time = t.times.back();
    interpolate_segments();
    check_rest();
    check_limits(limits);
    if (manifest) check_sidecar(*manifest);
    return out_;
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const { throw InputError(name_ + ": " + reason); }

  void check_times() {
    const auto& times = file_.table.times;
    if (times.size() < 2)
      fail("a knot file needs at least 2 knots (has " + std::to_string(times.size()) + ")");
    if (times[0] != 0.0) fail("line 2: t must start at 0 (got " + format_number(times[0]) + ")");
    for (std::size_t i = 1; i < times.size(); ++i) {
      if (!(times[i] > times[i - 1]))
        fail("line " + std::to_string(i + 2) + ": t = " + format_number(times[i]) + " does not increase");
    }
    out_.checks.emplace_back("rows: finite numbers, t from 0 and increasing");
  }

  void interpolate_segments() {
    const KnotTable& t = file_.table;
    for (std::size_t l = 0; l < t.lanes.size(); ++l) {
      KnotLaneCheck lane{.name = file_.lane_names[l], .final_position = t.lanes[l].back().position};
      for (std::size_t i = 0; i + 1 < t.knots(); ++i) {
        const SegmentExtremes e = segment_extremes(t.segment(l, i));
        lane.peak_velocity =
            std::max({lane.peak_velocity, std::abs(e.min_velocity), std::abs(e.max_velocity)});
        lane.peak_acceleration = std::max(lane.peak_acceleration, e.max_acceleration);
        lane.peak_deceleration = std::max(lane.peak_deceleration, -e.min_acceleration);
        lane.peak_jerk = std::max(lane.peak_jerk, e.max_abs_jerk);
      }
      out_.lanes.push_back(lane);
    }
  }

  void check_rest() {
    const KnotTable& t = file_.table;
    for (std::size_t l = 0; l < t.lanes.size(); ++l) {
      const double rest = kRestShare * std::max(1.0, out_.lanes[l].peak_velocity);
      for (const std::size_t i : {std::size_t(0), t.knots() - 1}) {
        const State& s = t.lanes[l][i];
        const bool still = std::abs(s.velocity) <= rest &&
                           (t.interpolation == KnotInterpolation::kCubicHermite || s.acceleration == 0.0);
        if (!still)
          fail("line " + std::to_string(i + 2) + ": " + file_.lane_names[l] + " is not at rest (velocity " +
               format_number(s.velocity) + ", acceleration " + format_number(s.acceleration) + ")");
      }
    }
    out_.checks.emplace_back("at rest at both ends");
  }

  void check_limits(const TrajectoryLimits& limits) {
    for (const KnotLaneCheck& lane : out_.lanes) {
      const auto over = [&](const char* option, const std::optional<double>& limit, double value) {
        if (limit && value > *limit * (1.0 + kRelativeSlack))
          fail(lane.name + ": the interpolated " + std::string(option + 2) + " reaches " +
               format_number(value) + ", over " + option + " " + format_number(*limit));
      };
      over("--velocity", limits.velocity, lane.peak_velocity);
      over("--acceleration", limits.acceleration, lane.peak_acceleration);
      over("--deceleration", limits.deceleration, lane.peak_deceleration);
      over("--jerk", limits.jerk, lane.peak_jerk);
    }
    if (limits.velocity || limits.acceleration || limits.deceleration || limits.jerk)
      out_.checks.emplace_back("within the given limits between knots");
  }

  void check_sidecar(const KnotManifest& m);

  std::string name_;
  const KnotFile& file_;
  KnotCheck out_;
};

void Checker::check_sidecar(const KnotManifest& m) {
  if (m.interpolation != out_.interpolation)
    fail("the sidecar says " + std::string(name_of(kKnotInterpolations, m.interpolation)) +
         ", the columns are " + std::string(name_of(kKnotInterpolations, out_.interpolation)));
  if (m.knots != out_.knots)
    fail("the sidecar says " + std::to_string(m.knots) + " knots, the file has " +
         std::to_string(out_.knots));
  if (std::abs(m.travel_time - out_.travel_time) > slack(m.travel_time))
    fail("the last t is " + format_number(out_.travel_time) + ", the sidecar's travel_time " +
         format_number(m.travel_time));
  if (m.lanes.size() != out_.lanes.size()) fail("the sidecar's axes differ from the file's columns");
  for (std::size_t l = 0; l < m.lanes.size(); ++l) {
    const KnotLaneFigures& s = m.lanes[l];
    const KnotLaneCheck& c = out_.lanes[l];
    if (s.name != c.name) fail("the sidecar's axis " + s.name + " is not the file's " + c.name);
    if (std::abs(c.final_position - s.final_position) > slack(s.final_position))
      fail(c.name + " ends at " + format_number(c.final_position) + ", the sidecar says " +
           format_number(s.final_position));
    const auto within = [&](const char* what, double value, double peak, double error) {
      if (value > peak + error + slack(peak))
        fail(c.name + ": the interpolated " + what + " " + format_number(value) + " is over the exact " +
             format_number(peak) + " plus the stated error " + format_number(error));
    };
    within("velocity", c.peak_velocity, s.peak_velocity, s.max_velocity_error);
    within("acceleration", c.peak_acceleration, s.peak_acceleration, s.max_acceleration_error);
    within("deceleration", c.peak_deceleration, s.peak_deceleration, s.max_acceleration_error);
  }
  if (m.period) {
    const auto& times = file_.table.times;
    for (std::size_t i = 1; i < times.size(); ++i) {
      if (!whole_periods(times[i] - times[i - 1], *m.period))
        fail("line " + std::to_string(i + 2) + ": the interval is not a whole number of periods of " +
             format_number(*m.period) + " s");
    }
  }
  out_.checks.emplace_back(
      "sidecar: knots, travel time, final positions, period, peaks within the stated errors");
}

}  // namespace

KnotCheck check_knot_file(const std::filesystem::path& file, const std::optional<KnotManifest>& manifest,
                          const TrajectoryLimits& limits) {
  const std::string text = read_text_file(file);
  if (manifest) {
    Sha256 hash;
    hash.update(text);
    if (hash.hex_digest() != manifest->sha256)
      throw InputError(file.string() +
                       ": the SHA-256 differs from the sidecar's (the file was changed or cut)");
  }
  const KnotFile parsed = parse_knot_csv(text, file.string());
  KnotCheck check = Checker(file.string(), parsed).run(manifest, limits);
  if (manifest) check.checks.insert(check.checks.begin(), "sha256 matches the sidecar");
  return check;
}

}  // namespace takt
