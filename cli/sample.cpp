#include "sample.hpp"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "takt/coordinated/motor_extremes.hpp"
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
#include "takt/spec/cell_file.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/path_file.hpp"
#include "takt/spec/profile_file.hpp"
#include "takt/version.hpp"

namespace takt::cli {

CLI::App* add_sample(CLI::App& app, SampleOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "sample",
      "Write the trajectory as CSV (t,position,velocity,acceleration,jerk) at t = k/rate, with a last "
      "row at exactly the travel time where position = distance. A move file (docs/move-spec.md) gives "
      "t,r,theta,z, the axes' velocities and accelerations, wafer_x, wafer_y, wafer_acceleration, "
      "slip_margin; a path file (docs/cell-spec.md) the same columns, and a dual-blade robot's path file "
      "(r_A, r_B) takt swap's trajectory.csv columns. "
      "The file appears whole or not at all.");
  cmd->add_option("spec", options.spec, "Profile spec, move or path file (TOML), see docs/profile-spec.md")
      ->required();
  cmd->add_option("--rate", options.rate, "Sampling rate [Hz], e.g. 10000 for a 10 kHz servo")->required();
  cmd->add_option("--out", options.out, "Output CSV file")->required();
  cmd->add_option(
      "--cell", options.cell,
      "Cell file (docs/cell-spec.md): with a move or path file on a frog-leg or scara arm, each row "
      "goes on with " +
          std::string(kMotorCsvHeader) + " [rad, rad/s, rad/s², rad/s³]");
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
                          const nlohmann::ordered_json& figures, bool with_motors) {
  nlohmann::ordered_json m;
  m["file"] = std::filesystem::path(options.out).filename().string();
  m["kind"] = figures["kind"];
  m["columns"] = with_motors ? std::string(kMoveCsvHeader) + "," + std::string(kMotorCsvHeader)
                             : std::string(kMoveCsvHeader);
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
  m["takt_version"] = version();
  return m.dump(2) + "\n";
}

// The cell's linkage when --cell names a frog-leg or scara cell and the motion stays within its
// reach (else an error naming the first instant out of it); none otherwise.
template <class Motion>
std::optional<Kinematics> motors_of(const SampleOptions& options, const Motion& move) {
  if (options.cell.empty()) return std::nullopt;
  const Cell cell = load_cell(options.cell);
  if (cell.kinematics.polar()) return std::nullopt;
  try {
    (void)least_fold(move, cell.kinematics);
  } catch (const InputError& e) {
    throw InputError(options.spec + ": " + e.what());
  }
  return cell.kinematics;
}

template <class Motion, class Figures>
int sample_move(const SampleOptions& options, const Motion& move, Figures figures) {
  const std::filesystem::path out(options.out);
  const std::optional<Kinematics> motors = motors_of(options, move);
  const TrajectoryExport written = write_move_csv(move, options.rate, out, motors ? &*motors : nullptr);
  if (options.sidecar)
    write_file_atomically(manifest_path(out),
                          move_manifest(options, move, written, figures(move), motors.has_value()), "--out");
  return 0;
}

// A dual-blade path's rows: both blades' columns, each blade's wafer while it carries one.
int sample_blades(const SampleOptions& options, const BladePathSpec& spec) {
  if (!options.cell.empty())
    throw InputError(
        "--cell: a dual-blade path's motors are not modelled (its robot is polar: docs/cell-spec.md)");
  if (options.sidecar)
    throw InputError("--sidecar: takt check reads a move's or a single-blade path's rows, not both blades'");
  (void)write_blade_csv(make_path(spec.paths.a, options.spec), make_path(spec.paths.b, options.spec),
                        spec.carried, options.rate, options.out);
  return 0;
}

}  // namespace

int run_sample(const SampleOptions& options) {
  const std::string text = read_text_file(options.spec);
  if (is_blade_path_text(text)) return sample_blades(options, parse_blade_path_spec(text, options.spec));
  if (is_move_text(text))
    return sample_move(options, make_move(parse_move_spec(text, options.spec), options.spec),
                       move_metrics_json);
  if (is_path_text(text))
    return sample_move(options, make_path(parse_path_spec(text, options.spec), options.spec),
                       path_metrics_json);
  if (!options.cell.empty())
    throw InputError(options.spec + ": kind must be \"move\" or \"path\" with --cell");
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
    if (!profile.rest_to_rest()) {
      const auto rates = [](const State& s) { return EndRates1D{s.velocity, s.acceleration}; };
      manifest.start = rates(profile.start_state());
      manifest.target = rates(profile.end_state());
    }
    write_file_atomically(manifest_path(out), format_trajectory_manifest(manifest), "--out");
  }
  return 0;
}

}  // namespace takt::cli
