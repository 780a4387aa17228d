#include "check.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "takt/error.hpp"
#include "takt/export/knot_check.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/io/trajectory_check.hpp"
#include "takt/io/trajectory_manifest.hpp"

namespace takt::cli {

CLI::App* add_check(CLI::App& app, CheckOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Verify an exported trajectory before a controller loads it. A sampled CSV (takt sample): rows of 5 "
      "finite numbers, time from 0 and increasing, at rest at both ends, position never going back, within "
      "the given limits; with its sidecar (FILE.csv.json, read when present) also the SHA-256, sample count, "
      "grid, final position and the profile's exact peaks. A pvt/pvat knot file (takt export): interpolated "
      "as the controller does, at rest at both ends, the limits held between knots (jerk: within segments); "
      "with its sidecar also the SHA-256, knots, travel time, final positions, period grid and the peaks "
      "within the stated errors. Prints JSON; a failed check is one error line and exit 2");
  cmd->add_option("csv", options.csv,
                  "Trajectory CSV (takt sample) or knot file (takt export --format pvt|pvat)")
      ->required();
  cmd->add_option("--sidecar", options.sidecar, "Sidecar JSON (default: CSV.json when it exists)");
  cmd->add_flag("--no-sidecar", options.no_sidecar, "Ignore the sidecar");
  cmd->add_option("--velocity", options.velocity, "Velocity limit [unit/s]");
  cmd->add_option("--acceleration", options.acceleration, "Acceleration limit [unit/s^2]");
  cmd->add_option("--deceleration", options.deceleration, "Deceleration limit, a magnitude [unit/s^2]");
  cmd->add_option("--jerk", options.jerk, "|jerk| limit [unit/s^3]");
  return cmd;
}

namespace {

TrajectoryLimits limits_of(const CheckOptions& options) {
  TrajectoryLimits limits{options.velocity, options.acceleration, options.deceleration, options.jerk};
  for (const auto& [name, value] : {std::pair{"--velocity", limits.velocity},
                                    {"--acceleration", limits.acceleration},
                                    {"--deceleration", limits.deceleration},
                                    {"--jerk", limits.jerk}}) {
    if (value && !(std::isfinite(*value) && *value > 0.0))
      throw InputError(std::string(name) + " must be a finite number > 0 (got " + format_number(*value) +
                       ")");
  }
  return limits;
}

// The sidecar to read: --sidecar, else FILE.json when it exists; none with --no-sidecar.
std::optional<std::filesystem::path> sidecar_of(const CheckOptions& options) {
  const std::filesystem::path csv(options.csv);
  const std::filesystem::path sidecar =
      options.sidecar.empty() ? manifest_path(csv) : std::filesystem::path(options.sidecar);
  if (!options.no_sidecar && (!options.sidecar.empty() || std::filesystem::exists(sidecar))) return sidecar;
  return std::nullopt;
}

bool is_knot_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string header;
  return in && std::getline(in, header) && is_knot_header(header);
}

nlohmann::ordered_json sidecar_json(const std::optional<std::filesystem::path>& sidecar) {
  return sidecar ? nlohmann::ordered_json(sidecar->string()) : nlohmann::ordered_json(nullptr);
}

int check_knots(const CheckOptions& options, const TrajectoryLimits& limits) {
  const std::optional<std::filesystem::path> sidecar = sidecar_of(options);
  std::optional<KnotManifest> manifest;
  if (sidecar) manifest = parse_knot_manifest(read_text_file(*sidecar), sidecar->string());
  const KnotCheck check = check_knot_file(options.csv, manifest, limits);
  nlohmann::ordered_json out;
  out["file"] = options.csv;
  out["ok"] = true;
  out["sidecar"] = sidecar_json(sidecar);
  out["interpolation"] = std::string(name_of(kKnotInterpolations, check.interpolation));
  out["knots"] = check.knots;
  out["travel_time"] = check.travel_time;
  for (const KnotLaneCheck& lane : check.lanes) {
    out["axes"][lane.name] = {{"final_position", lane.final_position},
                              {"peak_velocity", lane.peak_velocity},
                              {"peak_acceleration", lane.peak_acceleration},
                              {"peak_deceleration", lane.peak_deceleration},
                              {"peak_jerk", lane.peak_jerk}};
  }
  out["checks"] = check.checks;
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace

int run_check(const CheckOptions& options) {
  const TrajectoryLimits limits = limits_of(options);
  if (is_knot_file(options.csv)) return check_knots(options, limits);
  const std::filesystem::path csv(options.csv);
  const std::optional<std::filesystem::path> sidecar = sidecar_of(options);
  std::optional<TrajectoryManifest> manifest;
  if (sidecar) manifest = load_trajectory_manifest(*sidecar);
  const TrajectoryCheck check = check_trajectory_csv(csv, manifest, limits);
  nlohmann::ordered_json out;
  out["file"] = options.csv;
  out["ok"] = true;
  out["sidecar"] = sidecar_json(sidecar);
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
