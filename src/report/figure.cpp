#include "takt/report/figure.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"

namespace takt {
namespace {

// Ten colours that stay apart for most readers (and in greyscale print, by their lightness).
constexpr std::array<const char*, 14> kColours = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                                  "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22",
                                                  "#000000", "#aec7e8", "#98df8a", "#ff9896"};
// With a legend beside the plot, every panel keeps the same plot area so that their time axes align.
constexpr const char* kMargins = "set lmargin at screen 0.09\nset rmargin at screen 0.64\n";
constexpr int kWidth = 960;
constexpr int kPanelHeight = 300;
// The legend sits right of the first panel, one entry a row: the panel grows to hold every entry, so
// that gnuplot never wraps the legend into a second column over the curves.
constexpr int kKeyRowHeight = 22;
constexpr int kKeyPadding = 110;
// Bar charts: the legend above the bars, the rotated category labels below them.
constexpr int kBarHeight = 680;

std::string number_text(double value) {
  if (!std::isfinite(value)) return "";
  std::string one;
  append_csv_row(one, {value});
  one.pop_back();
  return one;
}

// A heat map's points: large squares coloured from the palette.
constexpr const char* kHeatMapStyle = "with points pt 5 ps 3.5 lc palette";

// A gnuplot string literal (double quotes: escapes are read).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}

std::string style_of(const FigureSeries& s, std::size_t index) {
  const std::string colour = std::string("lc rgb \"") + kColours[index % kColours.size()] + "\"";
  switch (s.style) {
    case FigureSeries::Style::kLines:
      return "with lines lw 2 " + colour;
    case FigureSeries::Style::kDashed:
      return "with lines lw 2 dt 2 " + colour;
    case FigureSeries::Style::kPoints:
      return "with points pt 7 ps 0.5 " + colour;
    case FigureSeries::Style::kLargePoints:
      return "with points pt 5 ps 1.6 " + colour;
    case FigureSeries::Style::kLinesPoints:
      return "with linespoints lw 2 pt 7 ps 1.2 " + colour;
  }
  return colour;
}

std::string xy_plots(const ReportFigure& f, const std::filesystem::path& csv) {
  std::ostringstream gp;
  const bool several = f.panels.size() > 1;
  if (several)
    gp << "set multiplot layout " << f.panels.size() << ",1 title " << quoted(f.title) << "\n";
  else
    gp << "set title " << quoted(f.title) << "\n";
  gp << kMargins;
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    const FigurePanel& panel = f.panels[p];
    gp << "set xlabel " << quoted(panel.x_label) << "\nset ylabel " << quoted(panel.y_label) << "\n";
    gp << (panel.log_y ? "set logscale y\nset format y \"10^{%T}\"\n"
                       : "unset logscale y\nset format y \"% h\"\n");
    if (panel.x_range)
      gp << "set xrange [" << panel.x_range->first << ":" << panel.x_range->second << "]\n";
    else
      gp << "set xrange [*:*]\n";
    if (p == 0)
      gp << "set key outside right top vertical Left reverse noautotitle\n";
    else
      gp << "unset key\n";
    if (panel.colour) gp << "set palette rgb 33,13,10\nset cblabel " << quoted(panel.colour_label) << "\n";
    gp << "plot ";
    bool first = true;
    for (double y : panel.reference_lines) {
      gp << (first ? "" : ", ") << y << " with lines lw 1 dt 3 lc rgb \"#555555\" notitle";
      first = false;
    }
    const std::string x = "column(" + quoted(f.columns.at(panel.x)) + ")";
    std::string y = "column(" + quoted(f.columns.at(panel.y)) + ")";
    if (panel.colour) y += "):(column(" + quoted(f.columns.at(*panel.colour)) + ")";
    // The CSV holds each series' points as one run of rows: `every` picks that run, which gnuplot
    // reads far faster than testing every row's series name. An empty series keeps its key entry.
    std::size_t row = 0;
    for (std::size_t i = 0; i < f.series.size(); ++i) {
      const FigureSeries& s = f.series[i];
      const std::size_t last = s.points.empty() ? row : row + s.points.size() - 1;
      gp << (first ? "" : ", \\\n     ") << (i == 0 ? quoted(csv.string()) : std::string("\"\""))
         << " using (" << x << "):(" << (s.points.empty() ? std::string("NaN") : y) << ") every ::" << row
         << "::" << last << " " << (panel.colour ? std::string(kHeatMapStyle) : style_of(s, i)) << " title "
         << quoted(s.name);
      row += s.points.size();
      first = false;
    }
    gp << "\n";
  }
  if (several) gp << "unset multiplot\n";
  return gp.str();
}

std::string bar_plots(const ReportFigure& f, const std::filesystem::path& csv) {
  std::ostringstream gp;
  gp << "set title " << quoted(f.title) << " offset 0,2\nset ylabel " << quoted(f.bar_label)
     << "\nunset xlabel\n"
     << "set style data histograms\nset style histogram clustered gap 1\n"
     << "set style fill solid 0.85 border -1\nset boxwidth 0.9\nset yrange [0:*]\n"
     << "set lmargin 26\nset rmargin 4\nset bmargin 21\n"
     << "set xtics rotate by 50 right nomirror\nset tmargin 5\nset key at graph 0.5, graph 1.02 center "
        "bottom horizontal Left reverse\n"
     << "set grid ytics\nplot ";
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    gp << (i ? ", " : "") << (i ? std::string("\"\"") : quoted(csv.string())) << " using " << (i + 2)
       << (i ? "" : ":xtic(1)") << " lc rgb \"" << kColours[i % kColours.size()] << "\" title "
       << quoted(f.series[i].name);
  }
  gp << "\n";
  return gp.str();
}

}  // namespace

std::string figure_csv(const ReportFigure& f) {
  std::string csv;
  if (f.bars) {
    csv = "category";
    for (const auto& s : f.series) csv.append(",").append(csv_field(s.name));
    csv += '\n';
    for (std::size_t c = 0; c < f.categories.size(); ++c) {
      csv += csv_field(f.categories[c]);
      for (const auto& s : f.series)
        csv.append(",").append(c < s.points.size() ? number_text(s.points[c].at(0)) : "");
      csv += '\n';
    }
    return csv;
  }
  csv = "series";
  for (const auto& c : f.columns) csv.append(",").append(csv_field(c));
  csv += '\n';
  for (const auto& s : f.series) {
    for (const auto& point : s.points) {
      csv += csv_field(s.name);
      for (double v : point) csv.append(",").append(number_text(v));
      csv += '\n';
    }
  }
  return csv;
}

std::string figure_gnuplot_script(const ReportFigure& f, const std::filesystem::path& csv,
                                  const std::filesystem::path& svg, const std::filesystem::path& png) {
  const int panel = std::max(kPanelHeight, kKeyRowHeight * int(f.series.size()) + kKeyPadding);
  const int height = f.bars ? kBarHeight : panel * int(std::max<std::size_t>(1, f.panels.size())) + 40;
  const std::string body = f.bars ? bar_plots(f, csv) : xy_plots(f, csv);
  std::ostringstream gp;
  gp << "# " << f.title << " (takt study; data: " << csv.filename().string() << ")\n"
     << "set datafile separator \",\"\nset datafile columnheaders\nset datafile missing \"\"\n"
     << "set grid\nset border lw 1\n"
     << "set terminal svg size " << kWidth << "," << height
     << " dynamic enhanced font \"Helvetica,13\" background \"white\"\n"
     << "set output " << quoted(svg.string()) << "\n"
     << body << "set output\n"
     << "set terminal pngcairo size " << kWidth << "," << height
     << " enhanced font \"Helvetica,11\" background \"white\"\n"
     << "set output " << quoted(png.string()) << "\n"
     << body << "set output\n";
  return gp.str();
}

namespace {

// Runs `gnuplot SCRIPT` without a shell; returns its exit status (127: not found) and its stderr.
std::pair<int, std::string> run_gnuplot(const std::filesystem::path& script) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw InputError("cannot start gnuplot: pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw InputError("cannot start gnuplot: fork failed");
  if (pid == 0) {
    dup2(pipe_fds[1], STDERR_FILENO);
    const int null_fd = open("/dev/null", O_RDWR);
    if (null_fd >= 0) {
      dup2(null_fd, STDIN_FILENO);
      dup2(null_fd, STDOUT_FILENO);
    }
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    const std::string path = script.string();
    execlp("gnuplot", "gnuplot", path.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(pipe_fds[1]);
  std::string messages;
  char buffer[4096];
  for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;) messages.append(buffer, size_t(n));
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, messages};
}

// gnuplot echoes the failing command, a caret line, then `"FILE" line N: MESSAGE`: the last line says it.
std::string last_message(const std::string& messages) {
  std::istringstream lines(messages);
  std::string last = "no message";
  for (std::string line; std::getline(lines, line);) {
    if (line.find_first_not_of(" ^\t") != std::string::npos) last = line;
  }
  return last;
}

}  // namespace

constexpr const char* kInstallHint = "(install it: apt-get install gnuplot-nox; or run with --no-plots)";

void require_gnuplot() {
  if (!gnuplot_runs()) throw InputError(std::string("gnuplot cannot be run ") + kInstallHint);
}

bool gnuplot_runs() {
  return run_gnuplot("/dev/null").first == 0;
}

void render_figure(const ReportFigure& f, const std::filesystem::path& folder) {
  const std::filesystem::path csv = folder / (f.id + ".csv");
  const std::filesystem::path script = folder / (f.id + ".gp");
  write_file_atomically(csv, figure_csv(f), "--out");
  const std::filesystem::path svg = folder / (f.id + ".svg"), png = folder / (f.id + ".png");
  const std::filesystem::path svg_tmp = folder / ("." + f.id + ".svg.tmp");
  const std::filesystem::path png_tmp = folder / ("." + f.id + ".png.tmp");
  // The script kept beside the data names the final files, so that a user can rerun it.
  write_file_atomically(script, figure_gnuplot_script(f, csv.filename(), svg.filename(), png.filename()),
                        "--out");
  const std::filesystem::path run_script = folder / ("." + f.id + ".gp.tmp");
  write_file_atomically(run_script, figure_gnuplot_script(f, csv, svg_tmp, png_tmp), "--out");
  const auto [status, messages] = run_gnuplot(run_script);
  std::error_code ignored;
  std::filesystem::remove(run_script, ignored);
  const bool drawn = status == 0 && std::filesystem::exists(svg_tmp) && std::filesystem::exists(png_tmp) &&
                     messages.find("warning") == std::string::npos;
  if (!drawn) {
    std::filesystem::remove(svg_tmp, ignored);
    std::filesystem::remove(png_tmp, ignored);
    if (status == 127) {
      throw InputError("figure " + f.id + ": gnuplot not found " + kInstallHint);
    }
    throw InputError("figure " + f.id + ": gnuplot failed: " + last_message(messages));
  }
  std::filesystem::rename(svg_tmp, svg);
  std::filesystem::rename(png_tmp, png);
}

}  // namespace takt
