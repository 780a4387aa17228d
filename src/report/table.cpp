#include "takt/report/table.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "takt/io/csv_table.hpp"

namespace takt {

void ReportTable::add_row(std::vector<TableCell> row) {
  if (row.size() != columns.size()) {
    throw std::logic_error("table " + id + ": a row of " + std::to_string(row.size()) + " cells for " +
                           std::to_string(columns.size()) + " columns");
  }
  rows.push_back(std::move(row));
}

std::size_t ReportTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  throw std::logic_error("table " + id + " has no column " + name);
}

TableCell cell(std::optional<double> value) {
  if (!value || !std::isfinite(*value)) return std::monostate{};
  return *value;
}

namespace {

std::string csv_text(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

}  // namespace

std::string table_csv(const ReportTable& table) {
  std::string csv;
  for (std::size_t i = 0; i < table.columns.size(); ++i)
    csv.append(i ? "," : "").append(csv_text(table.columns[i]));
  csv += '\n';
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) csv += ',';
      if (const auto* text = std::get_if<std::string>(&row[i])) {
        csv += csv_text(*text);
      } else if (const auto* number = std::get_if<double>(&row[i])) {
        std::string one;
        append_csv_row(one, {*number});
        one.pop_back();  // its newline
        csv += one;
      }
    }
    csv += '\n';
  }
  return csv;
}

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string format_significant(double value, int digits) {
  if (!std::isfinite(value)) return std::isnan(value) ? "NaN" : (value > 0 ? "∞" : "−∞");
  if (value == 0.0) return "0";
  const double magnitude = std::fabs(value);
  char buffer[64];
  if (magnitude >= 1e-3 && magnitude < 1e7) {
    const int decimals = std::max(0, digits - 1 - int(std::floor(std::log10(magnitude))));
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    std::string text = buffer;
    if (text.find('.') != std::string::npos) {
      while (text.back() == '0') text.pop_back();
      if (text.back() == '.') text.pop_back();
    }
    return text;
  }
  std::snprintf(buffer, sizeof buffer, "%.*e", std::max(0, digits - 1), value);
  return buffer;
}

std::string table_html(const ReportTable& table, int digits) {
  std::string html = "<div class=\"table\"><table id=\"table-" + table.id + "\">\n<caption>" +
                     html_escape(table.title) + " <a class=\"csv\" href=\"tables/" + table.id +
                     ".csv\">CSV</a></caption>\n<thead><tr>";
  if (!table.headings.empty() && table.headings.size() != table.columns.size())
    throw std::logic_error("table " + table.id + ": one heading per column");
  const auto& headings = table.headings.empty() ? table.columns : table.headings;
  for (const auto& h : headings) html += "<th>" + html_escape(h) + "</th>";
  html += "</tr></thead>\n<tbody>\n";
  for (const auto& row : table.rows) {
    html += "<tr>";
    for (const auto& c : row) {
      if (const auto* text = std::get_if<std::string>(&c)) {
        html += "<td class=\"text\">" + html_escape(*text) + "</td>";
      } else if (const auto* number = std::get_if<double>(&c)) {
        html += "<td>" + format_significant(*number, digits) + "</td>";
      } else {
        html += "<td class=\"empty\">–</td>";
      }
    }
    html += "</tr>\n";
  }
  html += "</tbody></table></div>\n";
  if (!table.note.empty()) html += "<p class=\"note\">" + html_escape(table.note) + "</p>\n";
  return html;
}

}  // namespace takt
