#include "ilc.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "takt/error.hpp"
#include "takt/ilc/learning_control.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/report/result_json.hpp"
#include "takt/spec/profile_file.hpp"
#include "takt/spec/robot_file.hpp"

namespace takt::cli {
namespace {

// Grids agree when every time stamp matches to this share of the step.
constexpr double kGridTolerance = 1e-6;

struct Log {
  std::vector<double> t;
  std::vector<double> position;
};

Log read_log(const std::string& path, const char* option) {
  const CsvTable table = read_csv_table(path);
  if (table.columns != std::vector<std::string>{"t", "position"}) {
    throw InputError(path + ": " + option + " must have the columns t,position");
  }
  Log log;
  for (const auto& row : table.rows) {
    log.t.push_back(row[0]);
    log.position.push_back(row[1]);
  }
  if (log.t.size() < 2) throw InputError(path + ": " + option + " needs at least 2 samples");
  return log;
}

std::string position_csv(const std::vector<double>& t, const std::vector<double>& position) {
  std::string csv = "t,position\n";
  for (std::size_t k = 0; k < t.size(); ++k) append_csv_row(csv, {t[k], position[k]});
  return csv;
}

}  // namespace

CLI::App* add_ilc(CLI::App& app, IlcOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "ilc",
      "Iterative learning control on the simulated robot: U(k+1) = L·[U(k) + a·E(k)] in the frequency "
      "domain. "
      "Writes DIR/ilc.json (iterations: rms_error, max_error, settling_time; converged) and DIR/input.csv");
  cmd->add_option("spec", options.spec, "Profile spec (TOML)")->required();
  cmd->add_option("--robot", options.robot, "Robot file (TOML); default: the built-in robot");
  cmd->add_option("--iterations", options.iterations, "Learning iterations")->capture_default_str();
  cmd->add_option("--gain", options.gain, "Learning gain a")->capture_default_str();
  cmd->add_option("--cutoff", options.cutoff, "Q-filter cut-off [Hz]")->capture_default_str();
  cmd->add_option("--out", options.out, "Output folder")->required();
  return cmd;
}

int run_ilc_command(const IlcOptions& options) {
  const Profile profile = rest_to_rest(load_profile_spec(options.spec), options.spec, "takt ilc");
  const RobotModel robot = options.robot.empty() ? default_robot() : load_robot_spec(options.robot);
  const IlcSettings settings{options.gain, options.cutoff, options.iterations};
  settings.validate();
  const double bound = ilc_convergence_bound(robot, settings);
  if (bound >= 1.0) {
    std::cerr << "warning: max |L(1 - aG)| = " << format_number(bound)
              << " >= 1: the learning may diverge (lower --gain or --cutoff)\n";
  }
  const IlcRun run = run_ilc(profile, robot, settings);
  nlohmann::ordered_json out;
  out["iterations"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < run.iterations.size(); ++i) {
    const IlcIteration& it = run.iterations[i];
    std::cerr << "ilc: iteration " << i << ": rms error " << format_number(it.rms_error) << ", settling "
              << (it.settling_time ? format_number(*it.settling_time) + " s" : std::string("none")) << '\n';
    out["iterations"].push_back(
        {{"rms_error", it.rms_error},
         {"max_error", it.max_error},
         {"settling_time", it.settling_time ? json_number(*it.settling_time) : nullptr}});
  }
  out["converged"] = run.converged;
  out["status"] = run.status;
  out["gain"] = settings.gain;
  out["cutoff"] = settings.cutoff;
  out["convergence_bound"] = run.convergence_bound;
  std::vector<double> t(run.input.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = double(k) / robot.rate;
  create_output_folder(options.out, "--out");
  const std::filesystem::path dir(options.out);
  write_file_atomically(dir / "input.csv", position_csv(t, run.input), "--out");
  write_file_atomically(dir / "ilc.json", out.dump(2) + "\n", "--out");
  std::cerr << "ilc: " << run.status << "; wrote " << dir.string() << "/{ilc.json,input.csv}\n";
  return 0;
}

CLI::App* add_ilc_step(CLI::App& app, IlcStepOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "ilc-step",
      "One learning step from a machine's logs (columns t,position on one time grid): the next input to run");
  cmd->add_option("--reference", options.reference, "The profile's command, REF.csv")->required();
  cmd->add_option("--input", options.input, "The input that was run, IN.csv")->required();
  cmd->add_option("--measured", options.measured, "The encoder log of that run, ENC.csv")->required();
  cmd->add_option("--gain", options.gain, "Learning gain a")->capture_default_str();
  cmd->add_option("--cutoff", options.cutoff, "Q-filter cut-off [Hz]")->capture_default_str();
  cmd->add_option("--out", options.out, "The next input, NEXT.csv")->required();
  return cmd;
}

int run_ilc_step(const IlcStepOptions& options) {
  const Log reference = read_log(options.reference, "--reference");
  const Log input = read_log(options.input, "--input");
  const Log measured = read_log(options.measured, "--measured");
  const double dt = (reference.t.back() - reference.t.front()) / double(reference.t.size() - 1);
  for (const auto& [log, path] :
       {std::pair{&input, &options.input}, std::pair{&measured, &options.measured}}) {
    if (log->t.size() != reference.t.size()) {
      throw InputError(*path + ": " + std::to_string(log->t.size()) + " samples, the reference has " +
                       std::to_string(reference.t.size()) + ": the time grids differ");
    }
    for (std::size_t k = 0; k < log->t.size(); ++k) {
      if (std::abs(log->t[k] - reference.t[k]) > kGridTolerance * dt) {
        throw InputError(*path + ": t = " + format_number(log->t[k]) + " where the reference has " +
                         format_number(reference.t[k]) + ": the time grids differ");
      }
    }
  }
  if (!(dt > 0.0)) throw InputError(options.reference + ": t must increase");
  const IlcSettings settings{options.gain, options.cutoff, 1};
  const std::vector<double> next =
      ilc_update(reference.position, input.position, measured.position, 1.0 / dt, settings);
  write_file_atomically(options.out, position_csv(reference.t, next), "--out");
  return 0;
}

}  // namespace takt::cli
