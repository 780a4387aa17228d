#include "takt/io/csv_table.hpp"

#include <charconv>
#include <cmath>

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"

namespace takt {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    std::string_view cell =
        line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t')) cell.remove_prefix(1);
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\t' || cell.back() == '\r'))
      cell.remove_suffix(1);
    cells.push_back(cell);
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

}  // namespace

CsvTable parse_csv_table(std::string_view text, std::string_view source) {
  const std::string where(source);
  CsvTable table;
  size_t line_number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;  // blank line
    const auto cells = split(line);
    const std::string at = where + ":" + std::to_string(line_number);
    if (table.columns.empty()) {
      for (const auto& c : cells) {
        if (c.empty()) throw InputError(at + ": empty column name in the header");
        table.columns.emplace_back(c);
      }
      continue;
    }
    if (cells.size() != table.columns.size()) {
      throw InputError(at + ": " + std::to_string(cells.size()) + " values, the header has " +
                       std::to_string(table.columns.size()) + " columns");
    }
    std::vector<double> row(cells.size());
    for (size_t i = 0; i < cells.size(); ++i) {
      const auto* first = cells[i].data();
      const auto* last = first + cells[i].size();
      const auto result = std::from_chars(first, last, row[i]);
      if (result.ec != std::errc() || result.ptr != last || !std::isfinite(row[i])) {
        throw InputError(at + ": column " + table.columns[i] + " is not a finite number ('" +
                         std::string(cells[i]) + "')");
      }
    }
    table.rows.push_back(std::move(row));
  }
  if (table.columns.empty()) throw InputError(where + ": empty file (a header line is required)");
  if (table.rows.empty()) throw InputError(where + ": no data rows after the header");
  return table;
}

void append_csv_row(std::string& csv, std::span<const double> values) {
  bool first = true;
  for (const double v : values) {
    if (!first) csv += ',';
    csv += format_number(v);
    first = false;
  }
  csv += '\n';
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (const char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

CsvTable read_csv_table(const std::filesystem::path& path) {
  return parse_csv_table(read_text_file(path), path.string());
}

}  // namespace takt
