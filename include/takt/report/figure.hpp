#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace takt {

/// One curve or point set of a figure. Every point has a value per figure column.
struct FigureSeries {
  enum class Style { kLines, kPoints, kLargePoints, kDashed, kLinesPoints };
  std::string name;  ///< legend entry and the `series` value in the figure's CSV
  Style style = Style::kLines;
  std::vector<std::vector<double>> points;
};

/// One panel of a figure: which columns it plots and how its axes read.
struct FigurePanel {
  std::size_t x = 0;  ///< column index
  std::size_t y = 1;
  std::string x_label;  ///< with unit, e.g. "time [s]"
  std::string y_label;
  bool log_y = false;
  std::vector<double> reference_lines;  ///< horizontal lines at these y values (e.g. a ±band)
  std::optional<std::pair<double, double>> x_range;
  /// A heat map: each point's colour is this column's value, read on a colour bar labelled `colour_label`.
  std::optional<std::size_t> colour;
  std::string colour_label;
};

/// A figure: its data (long-form CSV: series, then the columns) and its panels stacked top to
/// bottom, or a bar chart (one value per category and group).
struct ReportFigure {
  std::string id;       ///< file stem of figures/ID.{svg,png,csv,gp}
  std::string title;    ///< shown above the plot
  std::string caption;  ///< shown under it in the report
  std::vector<std::string> columns;
  std::vector<FigureSeries> series;
  std::vector<FigurePanel> panels;

  // Bar charts: categories on x, one bar per group (`series`, whose points are {value} per category).
  bool bars = false;
  std::vector<std::string> categories;
  std::string bar_label;  ///< y axis label of a bar chart
};

/// The figure's data as CSV: `series,COLUMNS…` with one line per point, or for a bar chart
/// `category,GROUPS…` with one line per category (an empty cell where a group has no value: NaN).
[[nodiscard]] std::string figure_csv(const ReportFigure& figure);

/// A gnuplot script that reads `csv` and writes `svg` and `png` (paths as given).
[[nodiscard]] std::string figure_gnuplot_script(const ReportFigure& figure, const std::filesystem::path& csv,
                                                const std::filesystem::path& svg,
                                                const std::filesystem::path& png);

/// Writes figures/ID.csv and ID.gp into `folder`, then renders ID.svg and ID.png with gnuplot (each
/// written to a temporary name and renamed when gnuplot succeeded). Throws InputError naming the
/// figure and gnuplot's first message on failure, or saying how to install gnuplot when it is missing.
void render_figure(const ReportFigure& figure, const std::filesystem::path& folder);

/// Throws InputError saying how to install gnuplot, or to run without figures, when it cannot be run.
void require_gnuplot();
/// Can gnuplot be run? (For outputs whose figures are optional.)
[[nodiscard]] bool gnuplot_runs();

}  // namespace takt
