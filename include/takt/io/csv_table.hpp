#pragma once

#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace takt {

/// A numeric CSV file: one header line of column names, then rows of finite numbers.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

/// Parses CSV text strictly: every row has the header's width and only finite numbers. Throws
/// InputError naming `source`, the line and the column at fault.
[[nodiscard]] CsvTable parse_csv_table(std::string_view text, std::string_view source);
[[nodiscard]] CsvTable read_csv_table(const std::filesystem::path& path);

/// Appends one row of numbers (shortest round-trip text, comma-separated) and a newline.
void append_csv_row(std::string& csv, std::span<const double> values);
inline void append_csv_row(std::string& csv, std::initializer_list<double> values) {
  append_csv_row(csv, std::span<const double>(values.begin(), values.size()));
}

/// A text as one CSV field: quoted when it holds a comma, a quote or a line break, its quotes doubled.
[[nodiscard]] std::string csv_field(std::string_view text);

}  // namespace takt
