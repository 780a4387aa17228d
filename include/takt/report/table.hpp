#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace takt {

/// One cell of a report table: text, a number, or empty (no value, e.g. the paper gives none).
using TableCell = std::variant<std::monostate, std::string, double>;

/// A report table: what the HTML shows and what `tables/ID.csv` holds, from one source.
struct ReportTable {
  std::string id;                     ///< file stem of tables/ID.csv; letters, digits, '_' and '-'
  std::string title;                  ///< caption
  std::string note;                   ///< a sentence under the table (may be empty)
  std::vector<std::string> columns;   ///< the CSV header: machine names
  std::vector<std::string> headings;  ///< what the page shows above each column; empty: the names
  std::vector<std::vector<TableCell>> rows;

  /// Appends a row; throws std::logic_error unless it has one cell per column.
  void add_row(std::vector<TableCell> row);
  /// The index of a column by name (std::logic_error when there is none).
  [[nodiscard]] std::size_t column(const std::string& name) const;
};

/// A number or an empty cell.
[[nodiscard]] TableCell cell(std::optional<double> value);

/// CSV: the header, then one line per row; numbers round-trip exactly, text is quoted when it holds a
/// comma, quote or newline, empty cells stay empty.
[[nodiscard]] std::string table_csv(const ReportTable& table);

/// An HTML <table> with the caption; numbers shown to `digits` significant digits.
[[nodiscard]] std::string table_html(const ReportTable& table, int digits = 5);

/// Escapes &, <, >, " for HTML text and attributes.
[[nodiscard]] std::string html_escape(const std::string& text);

/// A number to `digits` significant digits, without trailing zeros (1e-3 … 1e7 in fixed notation).
[[nodiscard]] std::string format_significant(double value, int digits);

}  // namespace takt
