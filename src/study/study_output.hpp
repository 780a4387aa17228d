#pragma once
// What the study prints and writes beside the report: summary.json and one line per move.

#include <optional>
#include <string>
#include <vector>

#include "move_study.hpp"
#include "study_steps.hpp"

namespace takt::study {

/// summary.json: per move the recommendation, the limits and every candidate with its verdict; with a
/// cell, its cycle (wafers per hour) and each leg's saving.
[[nodiscard]] std::string summary_json(const StudySpec& spec, const std::vector<MoveStudy>& moves,
                                       const std::optional<CellStudy>& cell, double wall_time);
/// One line per move: the recommended profile and its figures; with a cell, a line for its cycle.
[[nodiscard]] std::string summary_text(const std::vector<MoveStudy>& moves,
                                       const std::optional<CellStudy>& cell);

}  // namespace takt::study
