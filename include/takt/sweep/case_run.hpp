#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "takt/sweep/sweep_spec.hpp"

namespace takt {

/// One case to run: the command on the case's file with the sweep's options, into the case's folder.
struct CaseRun {
  std::string command;
  std::filesystem::path file;    ///< DIR/cases/NNNN/case.toml
  std::filesystem::path folder;  ///< DIR/cases/NNNN: the command's --out
  std::vector<SweepArg> args;
  std::filesystem::path working_folder;  ///< where relative paths start: the sweep file's folder
  std::optional<double> timeout;         ///< [s]
  std::filesystem::path executable;      ///< the takt command
};

/// How a case ended: done (its outputs complete), or failed with the command's message.
struct CaseOutcome {
  bool ok = false;
  std::string message;  ///< the command's last line on standard error, or why it was stopped
};

/// The words the case's command runs with: `takt COMMAND FILE --out FOLDER --NAME VALUE …`, with
/// --threads 1 where the command takes it and the args do not set it.
[[nodiscard]] std::vector<std::string> case_command_line(const CaseRun& run);

/// Runs one case (docs/sweep-spec.md, "Running"): the command as a child process of this one (killed
/// past the timeout, and with this process), then FOLDER/done.json, written last and atomically, with
/// how it ended and the SHA-256 of each output. The one function the command and the Python module
/// both run a case with.
CaseOutcome run_case(const CaseRun& run);

/// The outcome recorded in the case's done.json when every output it lists still has its digest and
/// it ran the same command line; none when the case must run (again).
[[nodiscard]] std::optional<CaseOutcome> completed_case(const CaseRun& run);

}  // namespace takt
