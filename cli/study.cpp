#include "study.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "takt/error.hpp"
#include "takt/report/figure.hpp"
#include "takt/spec/cell_file.hpp"
#include "takt/spec/study_file.hpp"
#include "takt/study/study.hpp"

namespace takt::cli {

CLI::App* add_study(CLI::App& app, StudyOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "study",
      "Rerun the paper's whole comparison (designs, comparators, slip, simulation, ILC, response surface) "
      "for a "
      "robot and its moves, and write DIR/index.html with tables (DIR/tables/*.csv), figures (DIR/figures/), "
      "DIR/study.toml and DIR/summary.json. Without STUDY.toml: the built-in study (examples/study.toml)");
  cmd->add_option("spec", options.spec, "Study file (TOML, docs/study.md); default: the built-in study");
  cmd->add_option("--out", options.out, "Output folder (created if missing)")->required();
  cmd->add_flag("--no-plots", options.no_plots,
                "Write the figures' data but do not render them (no gnuplot)");
  return cmd;
}

int run_study_command(const StudyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const StudySpec spec = options.spec.empty() ? default_study_spec() : load_study_spec(options.spec);
  if (!options.no_plots) require_gnuplot();  // before any work, so that nothing is half written
  const std::string source = options.spec.empty() ? "built-in study" : options.spec;
  StudyResult result = [&] {
    try {
      return run_study(spec, [](const std::string& line) { std::cerr << "study: " << line << '\n'; });
    } catch (const InputError& e) {
      throw InputError(source + ": " + e.what());
    }
  }();
  // The effective configuration beside the report: rerunning it reproduces the study.
  result.report.extra_files.insert(result.report.extra_files.begin(),
                                   {"study.toml", format_study_spec(spec)});
  if (spec.cell && !spec.cell->file.empty())
    result.report.extra_files.insert(
        result.report.extra_files.begin() + 1,
        {std::string(kStudyCellFile),
         format_cell_spec(spec.cell->cell, "the cell of the study's transfers")});
  if (spec.cell && spec.cell->linkage && !spec.cell->linkage->file.empty())
    result.report.extra_files.push_back(
        {std::string(kStudyLinkageFile),
         format_cell_spec(spec.cell->linkage->cell, "the arm the study's route also runs on")});
  if (spec.cell && spec.cell->cluster && !spec.cell->cluster->file.empty())
    result.report.extra_files.push_back(
        {std::string(kStudyClusterFile),
         format_cell_spec(spec.cell->cluster->cell, "the study's cluster tool")});
  std::cerr << "study: writing the report\n";
  write_report(result.report, options.out, !options.no_plots);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << result.summary_text;
  std::cerr << "study: done in " << seconds << " s; open "
            << (std::filesystem::path(options.out) / "index.html").string() << '\n';
  return 0;
}

}  // namespace takt::cli
