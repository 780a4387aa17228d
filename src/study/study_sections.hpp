#pragma once
// The report's sections: each reads the study's findings and only writes text, tables and figures.

#include <span>
#include <string>
#include <vector>

#include "move_study.hpp"
#include "study_steps.hpp"
#include "takt/report/html_report.hpp"

namespace takt::study {

using Style = FigureSeries::Style;

/// Ratios as "0.16 0.24 0.44".
[[nodiscard]] std::string ratios_text(std::span<const double> ratios);
/// How far `value` is from `reference` [%].
[[nodiscard]] double percent_difference(double value, double reference);
/// What a time saves on a reference: (1 − time / reference) · 100 [%].
[[nodiscard]] double saving_percent(double time, double reference);
/// A cycle leg as "from → to".
[[nodiscard]] std::string leg_name(const CycleLeg& leg);

/// Gives a table its page headings: each column name in words, with its unit (`unit`: the move's
/// length unit, mm or rad). The CSV files keep the names.
void add_headings(ReportTable& table, const std::string& unit);

/// A figure's group of candidates: "paper" (the paper's profiles and their S-curves), "takt" (the
/// rest), or "" (all, when the move is not the paper's).
struct FigureGroup {
  std::string id;
  std::vector<const Candidate*> members;
};
[[nodiscard]] std::vector<FigureGroup> figure_groups(const MoveStudy& m);
/// The group's words in a figure's title.
[[nodiscard]] std::string group_title(const std::string& group);
/// The residual vibration of a group's candidates after the move, or with ILC of the learnt runs.
[[nodiscard]] ReportFigure residual_figure(const MoveStudy& m, bool with_ilc, const FigureGroup& group = {});

[[nodiscard]] ReportSection summary_section(const StudySpec& spec, const std::vector<MoveStudy>& moves);
[[nodiscard]] ReportSection designs_section(const StudySpec& spec, const std::vector<MoveStudy>& moves);
[[nodiscard]] ReportSection comparators_section(const StudySpec& spec, const std::vector<MoveStudy>& moves);
[[nodiscard]] ReportSection slip_section(const StudySpec& spec, const std::vector<MoveStudy>& moves);
[[nodiscard]] ReportSection simulation_section(const StudySpec& spec, const std::vector<MoveStudy>& moves);
[[nodiscard]] ReportSection learning_section(const StudySpec& spec, const std::vector<MoveStudy>& moves);
[[nodiscard]] ReportSection response_surface_section(const ResponseSurfaceStudy& rsm);
[[nodiscard]] ReportSection settle_section(const std::vector<MoveStudy>& moves);
[[nodiscard]] ReportSection transfer_section(const CellStudy& cell);
/// Section 8's route on [cell.linkage]'s arm: its legs and cycle beside the cell's own robot, and a
/// leg's motor speeds against their limits (nothing without a linkage).
void add_linkage(ReportSection& section, const CellStudy& cell);
/// Section 8's cluster tool ([cell.cluster]): both sequences' cycles and lots side by side, and the
/// swap sequence's swaps.
void add_cluster(ReportSection& section, const CellStudy& cell);
[[nodiscard]] ReportSection calibration_section(const CalibrationStudy& calibration);

}  // namespace takt::study
