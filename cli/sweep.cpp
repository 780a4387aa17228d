#include "sweep.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "takt/error.hpp"
#include "takt/report/figure.hpp"
#include "takt/sweep/sweep_run.hpp"

namespace takt::cli {
namespace {

constexpr int kProgressSteps = 10;  // lines of progress when standard error is not a terminal

std::string seconds_text(double s) {
  return std::to_string(std::lround(s)) + " s";
}

void show_progress(const SweepProgress& p, bool terminal) {
  static std::size_t last_step = 0;
  const std::size_t ran = p.finished - p.skipped;
  const double rate = p.elapsed > 0.0 ? double(ran) / p.elapsed : 0.0;
  const std::size_t left = p.total - p.finished;
  std::string line = "sweep: " + std::to_string(p.finished) + "/" + std::to_string(p.total) + " cases (" +
                     std::to_string(p.failed) + " failed, " + std::to_string(p.skipped) + " done before)";
  if (rate > 0.0) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", rate);
    line += ", " + std::string(text) + " cases/s, " + seconds_text(double(left) / rate) + " left";
  }
  if (terminal) {
    std::cerr << '\r' << line << "\033[K" << (left == 0 ? "\n" : "") << std::flush;
    return;
  }
  const std::size_t step = p.total == 0 ? kProgressSteps : p.finished * kProgressSteps / p.total;
  if (step != last_step || left == 0 || p.finished == p.skipped) std::cerr << line << '\n';
  last_step = step;
}

}  // namespace

CLI::App* add_sweep(CLI::App& app, SweepOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run one command over many variants of a file (docs/sweep-spec.md): every case of SWEEP.toml, N "
      "at a time, each in DIR/cases/NNNN/ (case.toml, the command's outputs, done.json); a sweep run "
      "again skips the cases that are complete. Writes DIR/results.csv (a row a case), DIR/sweep.json "
      "and DIR/report/ (the figure against each varied key, a heat map for two)");
  cmd->add_option("sweep", options.sweep, "Sweep file (TOML, kind = \"sweep\")")->required();
  cmd->add_option("--out", options.out, "Output folder")->required();
  cmd->add_option("--workers", options.workers, "Cases run at once, each a child process")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return cmd;
}

int run_sweep_command(const SweepOptions& options) {
  const SweepSpec spec = load_sweep_spec(options.sweep);
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe");
  const bool figures = gnuplot_runs();
  if (!figures) std::cerr << "note: gnuplot is not installed; the sweep writes its report without figures\n";
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const std::vector<CaseResult> results =
      run_sweep(spec, options.out, executable, options.workers, figures,
                [&](const SweepProgress& p) { show_progress(p, terminal); });
  std::size_t failed = 0;
  for (const CaseResult& r : results) failed += r.outcome.ok ? 0 : 1;
  std::cerr << "sweep: " << results.size() - failed << " cases ok, " << failed << " failed; wrote "
            << options.out << "/results.csv\n";
  return 0;
}

}  // namespace takt::cli
