#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "takt/sweep/case_run.hpp"
#include "takt/sweep/sweep_cases.hpp"
#include "takt/sweep/sweep_spec.hpp"

namespace takt {

/// One finished case: its values, how it ended and its command's figures (null when it failed).
struct CaseResult {
  SweepCase values;
  CaseOutcome outcome;
  nlohmann::ordered_json figures;
};

/// The figures of a case that ended well: its command's summary without the run's own keys
/// (wall_time, threads, takt_version), so that a sweep's table does not depend on the machine.
[[nodiscard]] nlohmann::ordered_json case_figures(const SweepSpec& spec, const std::filesystem::path& folder);

/// DIR/results.csv: `case`, the varied keys, `status`, `message`, then every figure, nested keys
/// joined by dots and arrays by index (legs.0.transfer_time), in the order they first appear.
[[nodiscard]] std::string results_csv(const SweepSpec& spec, std::span<const CaseResult> results);

/// The same rows as records: the columns up to `message`, then the figures as the summary holds
/// them (arrays kept as arrays): what Python's takt.sweep returns.
[[nodiscard]] nlohmann::ordered_json results_records(const SweepSpec& spec,
                                                     std::span<const CaseResult> results);

/// DIR/sweep.json: the sweep as read, takt's version, the counts of cases done and failed, and the
/// wall time [s].
[[nodiscard]] nlohmann::ordered_json sweep_json(const SweepSpec& spec, std::span<const CaseResult> results,
                                                double wall_time);

/// Writes DIR/results.csv, DIR/sweep.json and DIR/report/ (the plotted figure against each varied
/// key, and for two keys a heat map), each atomically; the figures only when gnuplot runs (`with_figures`).
void write_sweep_results(const SweepSpec& spec, std::span<const CaseResult> results, double wall_time,
                         const std::filesystem::path& dir, bool with_figures);

}  // namespace takt
