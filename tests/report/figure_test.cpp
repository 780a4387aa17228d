#include "takt/report/figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/input_error.hpp"

namespace takt {
namespace {

ReportFigure xy_figure() {
  ReportFigure f{.id = "xy", .title = "Two curves"};
  f.columns = {"t", "v"};
  f.panels = {
      {.x = 0, .y = 1, .x_label = "time [s]", .y_label = "velocity [mm/s]", .reference_lines = {0.5}}};
  f.series = {{.name = "a", .points = {{0, 0}, {1, 1}}},
              {.name = "b, c", .points = {{0, 1}, {1, std::nan("")}}}};
  return f;
}

TEST(ReportFigure, LongFormCsvNamesTheSeriesOfEachPoint) {
  EXPECT_EQ(figure_csv(xy_figure()), "series,t,v\na,0,0\na,1,1\n\"b, c\",0,1\n\"b, c\",1,\n");
}

TEST(ReportFigure, BarCsvHasACategoryPerLine) {
  ReportFigure f{
      .id = "bars", .title = "Bars", .bars = true, .categories = {"one", "two"}, .bar_label = "ms"};
  f.series = {{.name = "paper", .points = {{1.0}, {std::nan("")}}},
              {.name = "model", .points = {{2.0}, {3.0}}}};
  EXPECT_EQ(figure_csv(f), "category,paper,model\none,1,2\ntwo,,3\n");
}

TEST(ReportFigure, ScriptReadsTheDataAndWritesBothImages) {
  const std::string gp = figure_gnuplot_script(xy_figure(), "xy.csv", "xy.svg", "xy.png");
  EXPECT_NE(gp.find("set output \"xy.svg\""), std::string::npos);
  EXPECT_NE(gp.find("set output \"xy.png\""), std::string::npos);
  EXPECT_NE(gp.find("\"xy.csv\" using"), std::string::npos);
  // Each series is its own run of the CSV's rows: "b, c" the third and fourth.
  EXPECT_NE(gp.find("every ::2::3 with lines"), std::string::npos);
  EXPECT_NE(gp.find("every ::0::1 with lines"), std::string::npos);
  EXPECT_NE(gp.find("set xlabel \"time [s]\""), std::string::npos);
  // The reference line does not take the data file's place.
  EXPECT_NE(gp.find("plot 0.5 with lines"), std::string::npos);
}

TEST(ReportFigure, AHeatMapColoursEachPointByItsColumn) {
  ReportFigure f{.id = "heat", .title = "Heat"};
  f.columns = {"x", "y", "wafers_per_hour"};
  FigurePanel panel{.x = 0, .y = 1, .x_label = "x", .y_label = "y"};
  panel.colour = 2;
  panel.colour_label = "wafers per hour";
  f.panels = {panel};
  f.series = {{.name = "cases", .points = {{0, 0, 200}, {1, 0, 210}}}};
  const std::string gp = figure_gnuplot_script(f, "heat.csv", "heat.svg", "heat.png");
  // x, y and the colour from the named columns; the palette and its bar's label before the plot.
  EXPECT_NE(gp.find("using (column(\"x\")):(column(\"y\")):(column(\"wafers_per_hour\"))"), std::string::npos)
      << gp;
  EXPECT_NE(gp.find("lc palette"), std::string::npos);
  EXPECT_LT(gp.find("set cblabel \"wafers per hour\""), gp.find("plot "));
  // A plain figure has no palette.
  EXPECT_EQ(figure_gnuplot_script(xy_figure(), "xy.csv", "xy.svg", "xy.png").find("palette"),
            std::string::npos);
}

TEST(ReportFigure, RendersSvgAndPngWithGnuplot) {
  if (!gnuplot_runs()) GTEST_SKIP() << "gnuplot is not installed";
  const auto dir = std::filesystem::temp_directory_path() / ("takt_figure_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  render_figure(xy_figure(), dir);
  for (const char* name : {"xy.svg", "xy.png", "xy.csv", "xy.gp"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / name)) << name;
  }
  std::ifstream svg(dir / "xy.svg");
  std::stringstream text;
  text << svg.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  // No temporary file is left beside them.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 4u);
  // A script gnuplot rejects fails with a message naming the figure, and leaves no image.
  ReportFigure bad = xy_figure();
  bad.id = "bad";
  bad.panels[0].y = 7;  // no such column
  EXPECT_THROW(render_figure(bad, dir), std::out_of_range);
  bad.panels[0].y = 1;
  bad.panels[0].log_y = true;
  bad.panels[0].reference_lines.clear();
  bad.series = {{.name = "a", .points = {{0, -1}, {1, -2}}}};  // nothing to draw on a log axis
  const std::string message = test::input_error_of([&] { render_figure(bad, dir); });
  EXPECT_NE(message.find("figure bad: gnuplot failed"), std::string::npos) << "[" << message << "]";
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.svg"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace takt
