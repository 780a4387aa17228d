#include "sample.hpp"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "takt/error.hpp"
#include "takt/export/move_csv.hpp"
#include "takt/export/trajectory_csv.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/sha256.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/io/trajectory_check.hpp"
#include "takt/io/trajectory_manifest.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/report/result_json.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/path_file.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt::cli {

CLI::App* add_sample(CLI::App& app, SampleOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "sample",
      "Write the trajectory as CSV (t,position,velocity,acceleration,jerk) at t = k/rate, with a last "
      "row at exactly the travel time where position = distance. A move file (docs/move-spec.md) gives "
      "t,r,theta,z, the axes' velocities and accelerations, wafer_x, wafer_y, wafer_acceleration, "
      "slip_margin; a path file (docs/cell-spec.md) the same columns. "
      "The file appears whole or not at all.");
  cmd->add_option("spec", options.spec, "Profile spec, move or path file (TOML), see docs/profile-spec.md")
      ->required();
  cmd->add_option("--rate", options.rate, "Sampling rate [Hz], e.g. 10000 for a 10 kHz servo")->required();
  cmd->add_option("--out", options.out, "Output CSV file")->required();
  cmd->add_flag(
      "--sidecar", options.sidecar,
      "Also write OUT.json: the file's SHA-256, sample count, rate, final position and the profile's "
      "exact peaks, for `takt check`");
  return cmd;
}

namespace {

// A move's or a path's sidecar: what was written and its exact wafer figures.
template <class Motion>
std::string move_manifest(const SampleOptions& options, const Motion& move, const TrajectoryExport& written,
                          const nlohmann::ordered_json& figures) {
  nlohmann::ordered_json m;
  m["file"] = std::filesystem::path(options.out).filename().string();
  m["kind"] = figures["kind"];
  m["columns"] = kMoveCsvHeader;
  m["rate"] = options.rate;
  m["samples"] = written.samples;
  m["travel_time"] = written.travel_time;
  m["sha256"] = written.sha256;
  m["spec_sha256"] = sha256_of_file(options.spec);
  m["target"] = {
      {"r", move.target()[Axis::kR]}, {"theta", move.target()[Axis::kTheta]}, {"z", move.target()[Axis::kZ]}};
  for (const char* key :
       {"sync", "peak_wafer_acceleration", "peak_wafer_acceleration_time", "min_slip_margin", "slip_ok"})
    m[key] = figures[key];
  return m.dump(2) + "\n";
}

template <class Motion, class Figures>
int sample_move(const SampleOptions& options, const Motion& move, Figures figures) {
  const std::filesystem::path out(options.out);
  const TrajectoryExport written = write_move_csv(move, options.rate, out);
  if (options.sidecar)
    write_file_atomically(manifest_path(out), move_manifest(options, move, written, figures(move)), "--out");
  return 0;
}

}  // namespace

int run_sample(const SampleOptions& options) {
  const std::string text = read_text_file(options.spec);
  if (is_move_text(text))
    return sample_move(options, make_move(parse_move_spec(text, options.spec), options.spec),
                       move_metrics_json);
  if (is_path_text(text))
    return sample_move(options, make_path(parse_path_spec(text, options.spec), options.spec),
                       path_metrics_json);
  const Profile profile = parse_profile_spec(text, options.spec);
  const std::filesystem::path out(options.out);
  const TrajectoryExport written = write_trajectory_csv(profile, options.rate, out);
  if (options.sidecar) {
    const ProfileMetrics m = compute_metrics(profile);
    TrajectoryManifest manifest{.file = out.filename().string(),
                                .kind = std::string(to_string(profile.kind())),
                                .rate = options.rate,
                                .samples = written.samples,
                                .travel_time = written.travel_time,
                                .distance = profile.distance(),
                                .final_position = written.final_position,
                                .sha256 = written.sha256,
                                .spec_sha256 = sha256_of_file(options.spec),
                                .peak_velocity = m.peak_velocity,
                                .peak_acceleration = m.peak_acceleration,
                                .peak_deceleration = m.peak_deceleration};
    if (std::isfinite(m.peak_jerk)) manifest.peak_jerk = m.peak_jerk;
    write_file_atomically(manifest_path(out), format_trajectory_manifest(manifest), "--out");
  }
  return 0;
}

CLI::App* add_check(CLI::App& app, CheckOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Verify an exported trajectory CSV before a controller loads it: rows of 5 finite numbers, time from 0 "
      "and increasing, at rest at both ends, position never going back, within the given limits; with its "
      "sidecar (FILE.csv.json, read when present) also the SHA-256, sample count, grid, final position and "
      "the profile's exact peaks. Prints JSON; a failed check is one error line and exit 2");
  cmd->add_option("csv", options.csv, "Trajectory CSV (takt sample)")->required();
  cmd->add_option("--sidecar", options.sidecar, "Sidecar JSON (default: CSV.json when it exists)");
  cmd->add_flag("--no-sidecar", options.no_sidecar, "Ignore the sidecar");
  cmd->add_option("--velocity", options.velocity, "Velocity limit [unit/s]");
  cmd->add_option("--acceleration", options.acceleration, "Acceleration limit [unit/s^2]");
  cmd->add_option("--deceleration", options.deceleration, "Deceleration limit, a magnitude [unit/s^2]");
  cmd->add_option("--jerk", options.jerk, "|jerk| limit [unit/s^3]");
  return cmd;
}

int run_check(const CheckOptions& options) {
  const std::filesystem::path csv(options.csv);
  std::optional<TrajectoryManifest> manifest;
  std::filesystem::path sidecar =
      options.sidecar.empty() ? manifest_path(csv) : std::filesystem::path(options.sidecar);
  if (!options.no_sidecar && (!options.sidecar.empty() || std::filesystem::exists(sidecar))) {
    manifest = load_trajectory_manifest(sidecar);
  }
  TrajectoryLimits limits{options.velocity, options.acceleration, options.deceleration, options.jerk};
  for (const auto& [name, value] : {std::pair{"--velocity", limits.velocity},
                                    {"--acceleration", limits.acceleration},
                                    {"--deceleration", limits.deceleration},
                                    {"--jerk", limits.jerk}}) {
    if (value && !(std::isfinite(*value) && *value > 0.0))
      throw InputError(std::string(name) + " must be a finite number > 0 (got " + format_number(*value) +
                       ")");
  }
  const TrajectoryCheck check = check_trajectory_csv(csv, manifest, limits);
  nlohmann::ordered_json out;
  out["file"] = options.csv;
  out["ok"] = true;
  out["sidecar"] = manifest ? nlohmann::ordered_json(sidecar.string()) : nlohmann::ordered_json(nullptr);
  out["samples"] = check.samples;
  out["travel_time"] = check.travel_time;
  out["final_position"] = check.final_position;
  out["peak_velocity"] = check.peak_velocity;
  out["peak_acceleration"] = check.peak_acceleration;
  out["peak_deceleration"] = check.peak_deceleration;
  out["peak_jerk"] = check.peak_jerk;
  out["checks"] = check.checks;
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace takt::cli
