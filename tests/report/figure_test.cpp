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

bool have_gnuplot() {
  try {
    require_gnuplot();
    return true;
  } catch (const InputError&) {
    return false;
  }
}

TEST(ReportFigure, RendersSvgAndPngWithGnuplot) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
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
