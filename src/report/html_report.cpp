#include "takt/report/html_report.hpp"

#include <set>

#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"

namespace takt {
namespace {

constexpr const char* kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; max-width: 1040px; margin: 2em auto; padding: 0 1em;
       color: #222; line-height: 1.45; }
h1 { font-size: 1.7em; margin-bottom: 0.2em; }
h2 { border-bottom: 2px solid #ddd; padding-bottom: 0.2em; margin-top: 2.2em; }
nav a { margin-right: 1em; }
div.table { overflow-x: auto; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.88em; }
caption { text-align: left; font-weight: bold; padding: 0.3em 0; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.55em; text-align: right; }
th { background: #f2f2f2; }
td.text { text-align: left; }
td.empty { color: #aaa; text-align: center; }
a.csv { font-weight: normal; font-size: 0.85em; margin-left: 0.6em; }
div.summary h2 { margin-top: 0.4em; }
.summary { background: #f4f8fc; border: 1px solid #bcd; border-radius: 6px; padding: 0.6em 1.2em; }
.summary table { background: white; }
figure { margin: 1.2em 0; }
figure img { width: 100%; max-width: 960px; border: 1px solid #eee; }
figcaption { font-size: 0.9em; color: #444; }
p.missing { color: #b00; font-weight: bold; }
p.note { font-size: 0.85em; color: #555; margin-top: -0.6em; }
)";

// A figure whose file is gone (a folder copied in part) says so in place of a broken image, and on
// the console, where a browser test reads it.
constexpr const char* kMissingFigures = R"(<script>
function taktMissing(img) {
  var note = document.createElement('p');
  note.className = 'missing';
  note.textContent = 'Figure file missing: ' + img.getAttribute('src');
  img.replaceWith(note);
  console.error('takt report: missing figure ' + img.getAttribute('src'));
}
document.querySelectorAll('figure img').forEach(function (img) {
  if (img.complete && img.naturalWidth === 0) taktMissing(img);
  else img.addEventListener('error', function () { taktMissing(img); });
});
</script>
)";

void check_id(const std::string& id, const char* what) {
  if (id.empty() || id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
    throw std::logic_error(std::string("report ") + what + " id '" + id + "' is not a file stem");
}

}  // namespace

std::string html_paragraph(const std::string& text) {
  return "<p>" + html_escape(text) + "</p>\n";
}

std::string report_html(const Report& report, bool with_figures) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     html_escape(report.title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  html += "<h1>" + html_escape(report.title) + "</h1>\n<nav>";
  for (const auto& s : report.sections) html += "<a href=\"#" + s.id + "\">" + html_escape(s.title) + "</a>";
  html += "</nav>\n<div class=\"summary\" id=\"" + report.summary.id + "\">\n<h2>" +
          html_escape(report.summary.title) + "</h2>\n";
  for (const auto& t : report.summary.tables) html += table_html(t);
  for (const auto& p : report.summary.paragraphs) html += p;
  html += "</div>\n";
  for (const auto& s : report.sections) {
    html += "<section id=\"" + s.id + "\">\n<h2>" + html_escape(s.title) + "</h2>\n";
    for (const auto& p : s.paragraphs) html += p;
    for (const auto& t : s.tables) html += table_html(t);
    for (const auto& f : s.figures) {
      html += "<figure id=\"figure-" + f.id + "\">\n";
      if (with_figures) {
        html += "<img src=\"figures/" + f.id + ".svg\" alt=\"" + html_escape(f.title) + "\">\n";
      }
      html += "<figcaption>" + html_escape(f.caption.empty() ? f.title : f.caption) + " ";
      if (with_figures) html += "<a href=\"figures/" + f.id + ".png\">PNG</a> ";
      html += "<a href=\"figures/" + f.id + ".csv\">data</a>";
      if (with_figures) html += " <a href=\"figures/" + f.id + ".gp\">gnuplot</a>";
      html += "</figcaption>\n</figure>\n";
    }
    html += "</section>\n";
  }
  html += kMissingFigures;
  html += "</body>\n</html>\n";
  return html;
}

void write_report(const Report& report, const std::filesystem::path& dir, bool with_figures) {
  std::set<std::string> tables, figures;
  std::vector<const ReportSection*> sections = {&report.summary};
  for (const auto& s : report.sections) sections.push_back(&s);
  for (const ReportSection* section : sections) {
    const ReportSection& s = *section;
    for (const auto& t : s.tables) {
      check_id(t.id, "table");
      if (!tables.insert(t.id).second) throw std::logic_error("report table id " + t.id + " twice");
    }
    for (const auto& f : s.figures) {
      check_id(f.id, "figure");
      if (!figures.insert(f.id).second) throw std::logic_error("report figure id " + f.id + " twice");
    }
  }
  create_output_folder(dir / "tables", "--out");
  create_output_folder(dir / "figures", "--out");
  for (const ReportSection* section : sections) {
    const ReportSection& s = *section;
    for (const auto& t : s.tables)
      write_file_atomically(dir / "tables" / (t.id + ".csv"), table_csv(t), "--out");
    for (const auto& f : s.figures) {
      if (with_figures)
        render_figure(f, dir / "figures");
      else
        write_file_atomically(dir / "figures" / (f.id + ".csv"), figure_csv(f), "--out");
    }
  }
  for (const auto& [name, content] : report.extra_files) write_file_atomically(dir / name, content, "--out");
  // The page last: it appears only once everything it links is in place.
  write_file_atomically(dir / "index.html", report_html(report, with_figures), "--out");
}

}  // namespace takt
