#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "takt/report/figure.hpp"
#include "takt/report/table.hpp"

namespace takt {

/// One part of a report: its heading, prose (HTML paragraphs, already escaped), tables, figures.
struct ReportSection {
  std::string id;  ///< anchor
  std::string title;
  std::vector<std::string> paragraphs;
  std::vector<ReportTable> tables;
  std::vector<ReportFigure> figures;
};

/// A whole report: a summary at the top, then its sections.
struct Report {
  std::string title;
  ReportSection summary;  ///< shown first, boxed
  std::vector<ReportSection> sections;
  std::vector<std::pair<std::string, std::string>> extra_files;  ///< name in the folder, content
};

/// Paragraph text to HTML: escaped, in <p>.
[[nodiscard]] std::string html_paragraph(const std::string& text);

/// The report page: one file, with its style inline and nothing fetched over the network; figures
/// are the SVGs under figures/ (with links to their PNG and data), tables link their CSV.
[[nodiscard]] std::string report_html(const Report& report, bool with_figures);

/// Writes DIR/index.html, DIR/tables/*.csv, DIR/figures/* (rendered when `with_figures`) and the
/// extra files, each atomically. Throws InputError when the folder cannot take them or gnuplot fails.
void write_report(const Report& report, const std::filesystem::path& dir, bool with_figures);

}  // namespace takt
