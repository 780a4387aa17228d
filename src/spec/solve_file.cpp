#include "takt/spec/solve_file.hpp"

#include <algorithm>
#include <charconv>
#include <utility>

#include "takt/error.hpp"
#include "takt/io/csv_table.hpp"

namespace takt {
namespace {

std::string_view without_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string> fields_of(std::string_view line) {
  std::vector<std::string> cells;
  for (size_t start = 0;;) {
    const size_t comma = line.find(',', start);
    cells.emplace_back(
        without_blanks(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

using ColumnPlaces = std::array<size_t, kSolveCaseColumns.size() + 1>;

// Where each of kSolveCaseColumns, then min_duration, sits in the file's header (the header's
// width for an absent min_duration).
ColumnPlaces column_places(const std::vector<std::string>& header, const std::string& at) {
  ColumnPlaces place{};
  place.fill(header.size());
  for (size_t i = 0; i < header.size(); ++i) {
    const auto known = std::find(kSolveCaseColumns.begin(), kSolveCaseColumns.end(), header[i]);
    if (known == kSolveCaseColumns.end() && header[i] != kSolveMinDurationColumn) {
      throw InputError(at + ": unknown column '" + header[i] +
                       "' (the columns are p0,v0,a0,pf,vf,af,v_max,v_min,a_max,a_min,j_max and an optional "
                       "min_duration)");
    }
    // min_duration, found at none of kSolveCaseColumns, takes the last slot.
    size_t& slot = place[size_t(known - kSolveCaseColumns.begin())];
    if (slot != header.size()) throw InputError(at + ": column '" + header[i] + "' appears twice");
    slot = i;
  }
  for (size_t k = 0; k < kSolveCaseColumns.size(); ++k) {
    if (place[k] == header.size())
      throw InputError(at + ": column '" + std::string(kSolveCaseColumns[k]) + "' is missing");
  }
  return place;
}

// The case of one row, or why a field is not a number (NaN and infinities are numbers here: the
// solver names them).
std::string read_case(const std::vector<std::string>& fields, const ColumnPlaces& place, SolveCase& c) {
  std::array<double, kSolveCaseColumns.size() + 1> x{};
  for (size_t k = 0; k < place.size(); ++k) {
    if (place[k] == fields.size()) continue;  // no min_duration column
    const std::string& text = fields[place[k]];
    if (k == kSolveCaseColumns.size() && text.empty()) continue;  // no least duration for this row
    const auto result = std::from_chars(text.data(), text.data() + text.size(), x[k]);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size()) {
      const std::string_view column =
          k < kSolveCaseColumns.size() ? kSolveCaseColumns[k] : kSolveMinDurationColumn;
      return std::string(column) + " is not a number ('" + text + "')";
    }
  }
  c.start = {x[0], x[1], x[2], 0.0};
  c.target = {x[3], x[4], x[5], 0.0};
  c.limits = {x[6], x[7], x[8], x[9], x[10]};
  c.min_duration = x[11];
  return "";
}

// The shortest text that reads back as exactly x, appended without a temporary string.
void append_number(std::string& csv, double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  csv.append(buffer, result.ptr);
}

void append_phases(std::string& csv, const JerkTrajectory& t) {
  bool first = true;
  for (const JerkPhase& phase : t.phases()) {
    if (!first) csv += ';';
    append_number(csv, phase.duration);
    csv += ':';
    append_number(csv, phase.jerk);
    first = false;
  }
}

}  // namespace

SolveCasesReader::SolveCasesReader(std::string_view text, std::string source)
    : text_(text), source_(std::move(source)) {
  const std::string_view line = next_line();
  if (line.empty()) throw InputError(source_ + ": empty file (a header line is required)");
  header_ = fields_of(line);
  place_ = column_places(header_, source_ + ":" + std::to_string(line_));
}

std::string_view SolveCasesReader::next_line() {
  while (pos_ < text_.size()) {
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    const std::string_view line = without_blanks(text_.substr(pos_, end - pos_));
    pos_ = end + 1;
    ++line_;
    if (!line.empty()) return line;
  }
  return {};
}

bool SolveCasesReader::next(SolveRow& row) {
  const std::string_view line = next_line();
  if (line.empty()) return false;
  const std::vector<std::string> cells = fields_of(line);
  if (cells.size() != header_.size()) {
    throw InputError(source_ + ":" + std::to_string(line_) + ": " + std::to_string(cells.size()) +
                     " fields, the header has " + std::to_string(header_.size()) + " columns");
  }
  row.text = line;
  row.input = {};
  row.error = read_case(cells, place_, row.input);
  return true;
}

std::string solve_results_header(const std::vector<std::string>& header) {
  std::string line;
  for (const std::string& column : header) line += column + ",";
  for (size_t i = 0; i < kSolveResultColumns.size(); ++i)
    line += std::string(kSolveResultColumns[i]) + (i + 1 < kSolveResultColumns.size() ? "," : "\n");
  return line;
}

void append_solve_result(std::string& csv, std::string_view case_text, const SolveOutcome& outcome) {
  csv += case_text;
  csv += ',';
  if (outcome.ok()) {
    append_number(csv, outcome.trajectory.duration());
    csv += ',';
    append_number(csv, outcome.trajectory.brake_duration());
    csv += ",ok,,";
    append_phases(csv, outcome.trajectory);
    csv += '\n';
  } else {
    csv += ",,error," + csv_field(outcome.error) + ",\n";
  }
}

}  // namespace takt
