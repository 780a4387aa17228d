#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace takt::cli {

struct StudyOptions {
  std::string spec;  ///< empty: the built-in study
  std::string out;
  bool no_plots = false;
};

/// `takt study [STUDY.toml] --out DIR`: the paper's whole comparison, written as a report.
CLI::App* add_study(CLI::App& app, StudyOptions& options);
int run_study_command(const StudyOptions& options);

}  // namespace takt::cli
