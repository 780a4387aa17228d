#pragma once
// What the study prints and writes beside the report: summary.json and one line per move.

#include <string>
#include <vector>

#include "move_study.hpp"

namespace takt::study {

/// summary.json: per move the recommendation, the limits and every candidate with its verdict.
[[nodiscard]] std::string summary_json(const StudySpec& spec, const std::vector<MoveStudy>& moves,
                                       double wall_time);
/// One line per move: the recommended profile and its figures.
[[nodiscard]] std::string summary_text(const std::vector<MoveStudy>& moves);

}  // namespace takt::study
