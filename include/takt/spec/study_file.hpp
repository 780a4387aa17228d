#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "takt/study/study_spec.hpp"

namespace takt {

/// The built-in study: the paper's robot and moves (the text of examples/study.toml).
[[nodiscard]] std::string_view default_study_text();
[[nodiscard]] StudySpec default_study_spec();

/// Throws InputError whose message starts with `source` and names the key at fault. A robot file
/// named by `robot_file` is read relative to `base_folder`.
[[nodiscard]] StudySpec parse_study_spec(std::string_view toml_text, std::string_view source,
                                         const std::filesystem::path& base_folder = {});
[[nodiscard]] StudySpec load_study_spec(const std::filesystem::path& path);

/// The study file that reads back as `spec`, every setting written out (the robot inline; a cell read
/// from a file as kStudyCellFile beside it, which format_cell_spec writes; the built-in cell by name).
[[nodiscard]] std::string format_study_spec(const StudySpec& spec);
inline constexpr std::string_view kStudyCellFile = "cell.toml";
/// The same for [cell.linkage]'s file.
inline constexpr std::string_view kStudyLinkageFile = "cell_linkage.toml";
/// The same for [cell.cluster]'s file.
inline constexpr std::string_view kStudyClusterFile = "cell_cluster.toml";

}  // namespace takt
