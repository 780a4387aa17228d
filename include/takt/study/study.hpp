#pragma once

#include <functional>
#include <string>

#include "takt/report/html_report.hpp"
#include "takt/study/study_spec.hpp"

namespace takt {

/// Called with one line of progress per step ("design linear: cubic", …).
using StudyProgress = std::function<void(const std::string&)>;

/// What a study found, ready to be written: the report (its tables, figures and the effective
/// configuration study.toml and summary.json as extra files) and the headline numbers as JSON.
struct StudyResult {
  Report report;
  std::string summary_json;
  std::string summary_text;  ///< one line per move: the recommended profile and its figures
};

/// Runs the paper's whole comparison for each move of `spec` (docs/study.md): Bezier designs beside
/// the paper's Table 5 profiles evaluated exactly, matched S-curves, the time-optimal S-curve and its
/// input-shaped form, the slip thresholds and the asymmetric design both ways, the simulation of every
/// profile, ILC, and the response-surface experiment; then recommends, per move, the profile with the
/// shortest move-and-settle among those that settle and keep the wafer from slipping with the
/// required safety factor. Throws InputError when a step cannot be carried out (naming it).
[[nodiscard]] StudyResult run_study(const StudySpec& spec, const StudyProgress& progress = {});

}  // namespace takt
