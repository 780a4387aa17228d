#include "takt/spec/calibration_file.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <thread>

#include "takt/error.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/sim/simulation.hpp"
#include "takt/spec/profile_file.hpp"
#include "takt/spec/robot_file.hpp"

namespace takt {
namespace {

// A logged sample is on the robot's grid when its time is within this share of a tick of k/rate.
constexpr double kGridTolerance = 1e-3;
constexpr int kMostStarts = 1000;

// The log's columns after t, each at most once: which of them a run logged.
const std::set<std::string, std::less<>> kLogChannels = {"encoder", "laser", "accelerometer"};

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_relative() ? base / p : p;
}

// The times of a table's first column: t = k/rate from 0, one row per tick.
void check_grid(const CsvTable& table, double rate, const std::string& file) {
  const double dt = 1.0 / rate;
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const double t = table.rows[k][0];
    const std::string at = file + ": line " + std::to_string(k + 2) + ": t = " + format_number(t);
    if (k > 0 && !(t > table.rows[k - 1][0])) throw InputError(at + " does not increase");
    if (std::abs(t - double(k) * dt) > kGridTolerance * dt) {
      throw InputError(at + " is not on the robot's " + format_number(rate) + " Hz grid (t = k/rate from 0)");
    }
  }
}

CsvTable read_log_table(const std::filesystem::path& path, double rate) {
  const CsvTable table = read_csv_table(path);
  const std::string file = path.string();
  if (table.columns.empty() || table.columns.front() != "t" || table.columns.size() < 2) {
    throw InputError(file + ": the columns must be t, then one or more of encoder, laser, accelerometer");
  }
  std::set<std::string, std::less<>> seen;
  for (std::size_t c = 1; c < table.columns.size(); ++c) {
    if (!kLogChannels.contains(table.columns[c]) || !seen.insert(table.columns[c]).second) {
      throw InputError(file + ": column '" + table.columns[c] +
                       "' is not one of encoder, laser, accelerometer (each at most once)");
    }
  }
  if (table.rows.size() < 2) throw InputError(file + ": the log has fewer than 2 samples");
  check_grid(table, rate, file);
  return table;
}

std::vector<double> column(const CsvTable& table, std::string_view name) {
  const auto it = std::find(table.columns.begin(), table.columns.end(), name);
  if (it == table.columns.end()) return {};
  const auto c = std::size_t(it - table.columns.begin());
  std::vector<double> v;
  for (const auto& row : table.rows) v.push_back(row[c]);
  return v;
}

// A logged command (t,position on the grid): its states over the log's ticks, and when it comes to rest.
void read_command(CalibrationRun& run, const std::filesystem::path& path, double rate, std::size_t ticks) {
  const CsvTable table = read_csv_table(path);
  const std::string file = path.string();
  if (table.columns != std::vector<std::string>{"t", "position"})
    throw InputError(file + ": the columns must be t,position");
  check_grid(table, rate, file);
  if (table.rows.size() < ticks) {
    throw InputError(file + ": the command ends at t = " + format_number(table.rows.back()[0]) +
                     " s, before the log does");
  }
  const std::vector<double> position = column(table, "position");
  for (std::size_t k = 0; k < ticks; ++k)
    run.command.push_back(differenced_state(position, (long long)k, rate));
  std::size_t last_change = 0;
  for (std::size_t k = 1; k < position.size(); ++k) {
    if (position[k] != position[k - 1]) last_change = k;
  }
  run.end_of_move = double(last_change) / rate;
}

}  // namespace

namespace {

// Runs an action that reads a file a key names, prefixing its InputError with the key.
template <class Read>
auto keyed(const std::string& key, Read read) {
  try {
    return read();
  } catch (const InputError& e) {
    throw InputError(key + ": " + e.what());
  }
}

void read_log(CalibrationRun& run, TomlReader& t, const std::filesystem::path& base, double rate) {
  const std::filesystem::path path = resolve(base, t.path("log"));
  run.name = path.filename().string();
  const CsvTable table = keyed(t.field("log"), [&] { return read_log_table(path, rate); });
  run.encoder = column(table, "encoder");
  run.laser = column(table, "laser");
  run.accelerometer = column(table, "accelerometer");
  const std::size_t ticks = table.rows.size();
  if (run.profile) {
    const double end = table.rows.back()[0];
    if (end < run.profile->duration()) {
      throw InputError(t.field("log") + ": " + path.string() + ": the log ends at t = " + format_number(end) +
                       " s, before the profile does (" + format_number(run.profile->duration()) + " s)");
    }
    Profile::Hint hint;
    for (std::size_t k = 0; k < ticks; ++k) run.command.push_back(run.profile->at(double(k) / rate, hint));
    run.end_of_move = run.profile->duration();
  } else {
    const std::filesystem::path command = resolve(base, t.path("command"));
    keyed(t.field("command"), [&] { read_command(run, command, rate, ticks); });
  }
}

CalibrationRun read_run(TomlReader& t, const std::filesystem::path& base, double rate) {
  CalibrationRun run;
  if (t.has("profile") == t.has("command")) {
    throw InputError(t.field("profile") + ": give either profile or command");
  }
  if (t.has("log") == t.has("settling_time")) {
    throw InputError(t.field("log") + ": give either log or settling_time");
  }
  if (t.has("profile")) {
    const std::filesystem::path path = resolve(base, t.path("profile"));
    run.name = path.filename().string();
    run.profile = keyed(t.field("profile"), [&] {
      return rest_to_rest(load_profile_spec(path), path.string(), "a calibration run");
    });
    run.end_of_move = run.profile->duration();
  }
  if (t.has("log")) {
    read_log(run, t, base, rate);
  } else {
    if (!run.profile)
      throw InputError(t.field("settling_time") + ": a settling time needs the run's profile");
    const double s = t.number("settling_time");
    if (!(s >= 0.0))
      throw InputError(t.field("settling_time") + " must be >= 0 s (got " + format_number(s) + ")");
    run.settling_time = s;
    run.settling_time_std = t.optional_number("settling_time_std").value_or(kDefaultSettlingTimeStd);
    if (!(run.settling_time_std > 0.0)) {
      throw InputError(t.field("settling_time_std") + " must be > 0 s (got " +
                       format_number(run.settling_time_std) + ")");
    }
  }
  t.reject_unknown("in a [[run]]", {"profile", "command", "log", "settling_time", "settling_time_std"});
  return run;
}

ImpactTest read_impact(TomlReader& t, const std::filesystem::path& base) {
  const std::filesystem::path path = resolve(base, t.path("log"));
  ImpactTest test{path.filename().string(), {}};
  const CsvTable table = keyed(t.field("log"), [&] { return read_csv_table(path); });
  if (table.columns != std::vector<std::string>{"t", "z"}) {
    throw InputError(t.field("log") + ": " + path.string() + ": the columns must be t,z");
  }
  test.record.t = column(table, "t");
  test.record.z = column(table, "z");
  t.reject_unknown("in an [[impact]]", {"log"});
  return test;
}

CalibrationOptions read_fit(TomlReader& root) {
  CalibrationOptions o;
  o.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  if (auto fit = root.table("fit")) {
    o.starts = fit->integer_in("starts", 1, kMostStarts, o.starts);
    o.seed = unsigned(fit->integer_in("seed", 0, 0xFFFFFFFFLL, o.seed));
    o.threads = fit->integer_in("threads", 1, 256, o.threads);
    fit->reject_unknown("in [fit]", {"starts", "seed", "threads"});
  }
  return o;
}

}  // namespace

CalibrationSpec parse_calibration_spec(std::string_view text, std::string_view source,
                                       const std::filesystem::path& base) {
  return read_toml(text, source, [&](TomlReader& root) {
    if (root.string("kind") != "calibration") throw InputError("kind must be \"calibration\"");
    CalibrationSpec spec;
    spec.robot = root.has("robot") ? keyed(root.field("robot"),
                                           [&] { return load_robot_spec(resolve(base, root.path("robot"))); })
                                   : default_robot();
    for (const std::string& name : root.strings("free")) {
      const std::string key = "free[" + std::to_string(spec.free.size()) + "]";
      spec.free.push_back(keyed(key, [&] { return RobotParameter(name, spec.robot); }));
    }
    spec.options = read_fit(root);
    if (root.has("run")) {
      for (TomlReader& run : root.tables("run"))
        spec.data.runs.push_back(read_run(run, base, spec.robot.rate));
    }
    if (root.has("impact")) {
      for (TomlReader& impact : root.tables("impact")) spec.data.impacts.push_back(read_impact(impact, base));
    }
    root.reject_unknown("in a calibration file", {"kind", "robot", "free", "fit", "run", "impact"});
    return spec;
  });
}

CalibrationSpec load_calibration_spec(const std::filesystem::path& path) {
  return parse_calibration_spec(read_text_file(path), path.string(), path.parent_path());
}

}  // namespace takt
