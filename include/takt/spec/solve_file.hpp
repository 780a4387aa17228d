#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "takt/profile/time_optimal_batch.hpp"

namespace takt {

/// The columns a `takt solve` cases file must have, in any order (docs/profile-spec.md, "takt solve").
inline constexpr std::array<std::string_view, 11> kSolveCaseColumns{
    "p0", "v0", "a0", "pf", "vf", "af", "v_max", "v_min", "a_max", "a_min", "j_max"};
/// The column a cases file may add: the least duration of each motion [s] (an empty field: none).
inline constexpr std::string_view kSolveMinDurationColumn = "min_duration";
/// The columns results add after the cases' own.
inline constexpr std::array<std::string_view, 5> kSolveResultColumns{"duration", "brake_duration", "status",
                                                                     "message", "phases"};

/// One row of a cases file: its text as written (results repeat it), its case, and why the row could
/// not be read when a field is not a number ("" otherwise).
struct SolveRow {
  std::string_view text;
  SolveCase input;
  std::string error;
};

/// Reads a cases file row by row, so that a batch of any size needs memory for its text alone. The
/// header must name every column of kSolveCaseColumns once, kSolveMinDurationColumn at most once, and
/// nothing else, and every row must have
/// the header's width: else InputError naming `source`, the line and the column. A field that is
/// not a number spoils its row only.
class SolveCasesReader {
 public:
  SolveCasesReader(std::string_view text, std::string source);
  [[nodiscard]] const std::vector<std::string>& header() const { return header_; }
  /// The next row into `row`; false at the end of the file.
  bool next(SolveRow& row);

 private:
  std::string_view next_line();
  std::string_view text_;
  std::string source_;
  std::vector<std::string> header_;
  std::array<std::size_t, kSolveCaseColumns.size() + 1> place_{};  ///< the last: min_duration's
  std::size_t pos_ = 0, line_ = 0;
};

/// The results' header line: the cases' columns, then kSolveResultColumns.
[[nodiscard]] std::string solve_results_header(const std::vector<std::string>& header);

/// Appends one result row: the case's text, then its duration and brake duration [s], `ok` or
/// `error`, the message, and the phases as `duration:jerk` pairs joined by `;`, the brake's first,
/// each number in the shortest text that reads back to the same double.
void append_solve_result(std::string& csv, std::string_view case_text, const SolveOutcome& outcome);

}  // namespace takt
