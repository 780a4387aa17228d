#include "design.hpp"

#include <atomic>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "takt/design/design_run.hpp"
#include "takt/design/move_design.hpp"
#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/report/result_json.hpp"
#include "takt/spec/design_file.hpp"
#include "takt/spec/move_design_file.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt::cli {
namespace {

// Every 25 generations, and the last: enough to see it move, not a log.
constexpr int kProgressEvery = 25;

// A designed profile as a spec file: a Bezier profile's ramps or a limit-driven profile's limits,
// and its [shaper] table when shaped.
std::string spec_text(const Profile& profile, const std::optional<MotionLimits>& limits,
                      const std::string& comment) {
  return format_designed_spec(profile, limits, comment);
}

std::string front_csv(const FrontTable& front) {
  std::string csv;
  for (std::size_t i = 0; i < front.columns.size(); ++i) csv.append(i ? "," : "").append(front.columns[i]);
  csv += '\n';
  for (const auto& row : front.rows) append_csv_row(csv, row);
  return csv;
}

}  // namespace

CLI::App* add_design(CLI::App& app, DesignOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "design",
      "Design profiles with NSGA-II under the wafer-slip limits: Bezier profiles trading travel time against "
      "peak "
      "jerk (the paper's), or with optimizer.objective = \"move-and-settle\" Bezier or time-optimal profiles "
      "for travel + settling on the robot, optionally robust to a drifting mode. Writes DIR/pareto.csv (the "
      "strict "
      "Pareto front), DIR/knee.toml (a profile spec), DIR/sensitivity.csv and DIR/summary.json (and "
      "DIR/best.toml "
      "for move-and-settle)");
  cmd->add_option("spec", options.spec, "Design spec (TOML), see docs/design-spec.md")->required();
  cmd->add_option("--out", options.out, "Output folder (created if missing)")->required();
  return cmd;
}

namespace {

// What one design writes, computed before anything is written.
struct DesignOutputs {
  std::vector<std::pair<std::string, std::string>> files;  // name, content
  nlohmann::ordered_json summary;
};

DesignOutputs design_one(const DesignSpec& spec, const std::string& source, const DesignProgress& progress) {
  const DesignRun run = run_design(spec, design_robot(spec, source), source, progress);
  DesignOutputs out;
  out.summary = design_summary_json(run);
  std::string sensitivity = "frequency_multiple,frequency,settling_time,move_and_settle,settled\n";
  for (const SensitivityPoint& p : run.sensitivity) {
    const auto& s = p.prediction;
    append_csv_row(sensitivity, {p.multiple, p.frequency, s.settling_time.value_or(s.envelope_settling),
                                 s.move_and_settle(), s.settling_time ? 1.0 : 0.0});
  }
  out.files.emplace_back("pareto.csv", front_csv(run.front));
  out.files.emplace_back("sensitivity.csv", sensitivity);
  if (run.knee_score) {
    out.files.emplace_back(
        "best.toml", spec_text(run.best_profile, run.best_limits,
                               "the smallest " + run.front.columns[0] + " on the Pareto front of " + source));
  }
  if (run.decel_front) out.files.emplace_back("decel_pareto.csv", front_csv(*run.decel_front));
  out.files.emplace_back("knee.toml",
                         spec_text(run.knee, run.knee_limits, "knee of the Pareto front of " + source));
  out.files.emplace_back("summary.json", out.summary.dump(2) + "\n");
  return out;
}

void write_outputs(const std::filesystem::path& dir, const DesignOutputs& outputs) {
  create_output_folder(dir, "--out");
  for (const auto& [name, content] : outputs.files) write_file_atomically(dir / name, content, "--out");
}

}  // namespace

namespace {

// A move design (kind = "move"): DIR/best.toml, a move file, and DIR/summary.json.
int run_move_design(const DesignOptions& options, const std::string& text) {
  const MoveDesignSpec spec = parse_move_design_spec(text, options.spec);
  const MoveDesign design = [&] {
    try {
      return design_move(spec);
    } catch (const InputError& e) {
      throw InputError(options.spec + ": " + e.what());
    }
  }();
  const nlohmann::ordered_json summary = move_design_summary_json(design, spec.optimizer);
  const std::filesystem::path dir(options.out);
  write_outputs(
      dir,
      {{{"best.toml", format_move_spec(design.best, "the fastest slip-safe move found for " + options.spec)},
        {"summary.json", summary.dump(2) + "\n"}},
       summary});
  std::cerr << "design: travel time " << summary["travel_time"] << " s, sequential "
            << summary["sequential_time"] << " s (saving " << summary["saving_percent"]
            << " %), min slip margin " << summary["min_slip_margin"] << "; wrote " << dir.string() << "/\n";
  return 0;
}

}  // namespace

int run_design(const DesignOptions& options) {
  const std::string text = read_text_file(options.spec);
  if (is_move_text(text)) return run_move_design(options, text);
  const DesignInput input = load_design_input(options.spec);
  const std::filesystem::path dir(options.out);
  if (!input.batch) {
    const auto progress = [](int generation, int generations, std::size_t front) {
      if (generation % kProgressEvery == 0 || generation == generations) {
        std::cerr << "design: generation " << generation << "/" << generations << ", front " << front << '\n';
      }
    };
    const DesignOutputs outputs = design_one(input.moves.front().spec, options.spec, progress);
    write_outputs(dir, outputs);
    const auto& knee = outputs.summary["knee"];
    std::cerr << "design: " << outputs.summary["front_size"] << " designs on the front, knee travel time "
              << knee["travel_time"] << " s, peak jerk " << knee["peak_jerk"] << "; wrote " << dir.string()
              << "/\n";
    return 0;
  }
  // A batch: moves in parallel, each its own design; nothing is written unless all succeed.
  const std::size_t n = input.moves.size();
  std::vector<std::optional<DesignOutputs>> outputs(n);
  std::vector<std::string> errors(n);
  std::atomic<std::size_t> next{0};
  std::mutex log;
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      const NamedDesignSpec& move = input.moves[i];
      try {
        outputs[i] = design_one(move.spec, options.spec + ": move \"" + move.name + "\"", {});
        const std::lock_guard lock(log);
        std::cerr << "design: move " << move.name << " done, knee travel time "
                  << outputs[i]->summary["knee"]["travel_time"] << " s\n";
      } catch (const InputError& e) {
        errors[i] = e.what();
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(n, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  for (const auto& e : errors) {
    if (!e.empty()) throw InputError(e);
  }
  nlohmann::ordered_json batch = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < n; ++i) {
    write_outputs(dir / input.moves[i].name, *outputs[i]);
    batch.push_back({{"name", input.moves[i].name},
                     {"folder", input.moves[i].name},
                     {"knee", outputs[i]->summary["knee"]},
                     {"front_size", outputs[i]->summary["front_size"]},
                     {"hypervolume", outputs[i]->summary["hypervolume"]}});
  }
  write_file_atomically(dir / "batch.json", batch.dump(2) + "\n", "--out");
  std::cerr << "design: " << n << " moves; wrote " << dir.string() << "/{" << input.moves.front().name
            << ",…}/ and batch.json\n";
  return 0;
}

}  // namespace takt::cli
