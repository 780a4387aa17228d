#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "takt/sweep/case_run.hpp"
#include "takt/sweep/sweep_cases.hpp"
#include "takt/sweep/sweep_results.hpp"
#include "takt/sweep/sweep_spec.hpp"

namespace takt {

/// A sweep's cases, each with the run that makes it (what a local pool or a Dask cluster runs) and,
/// once known, how it ended (a complete earlier run, or this one).
struct SweepPlan {
  std::vector<SweepCase> cases;
  std::vector<CaseRun> runs;
  std::vector<std::optional<CaseOutcome>> outcomes;
};

/// The plan of the sweep in DIR, without touching DIR (outcomes unknown); `executable` is the takt
/// command the cases run.
[[nodiscard]] SweepPlan plan_sweep(const SweepSpec& spec, const std::filesystem::path& dir,
                                   const std::filesystem::path& executable);

/// The plan, laid out: DIR/cases/NNNN/case.toml written for every case (the same bytes again on a
/// resumed sweep), and the outcome of each case complete already (completed_case()).
[[nodiscard]] SweepPlan prepare_sweep(const SweepSpec& spec, const std::filesystem::path& dir,
                                      const std::filesystem::path& executable);

/// Every case's result once all have run: its figures read from its folder, its outcome the plan's,
/// or where the plan does not know it (a cluster ran it), read back from its done.json (a case
/// without a complete one is an error naming it).
[[nodiscard]] std::vector<CaseResult> gather_results(const SweepSpec& spec, const SweepPlan& plan);

/// How far a sweep has come.
struct SweepProgress {
  std::size_t total = 0;
  std::size_t finished = 0;  ///< run now or complete before
  std::size_t failed = 0;
  std::size_t skipped = 0;  ///< complete from an earlier run
  double elapsed = 0.0;     ///< [s]
};

/// Runs every case the plan has not complete, `workers` at a time (each a child process), reporting
/// after each; then DIR/results.csv, DIR/sweep.json and DIR/report/. Returns the results.
std::vector<CaseResult> run_sweep(const SweepSpec& spec, const std::filesystem::path& dir,
                                  const std::filesystem::path& executable, int workers, bool with_figures,
                                  const std::function<void(const SweepProgress&)>& progress);

}  // namespace takt
