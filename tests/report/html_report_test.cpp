#include "takt/report/html_report.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/files.hpp"

namespace takt {
namespace {

namespace fs = std::filesystem;

Report small_report() {
  ReportTable t{.id = "speeds", .title = "Speeds & <feeds>", .columns = {"profile", "travel_time"}};
  t.add_row({std::string("a"), 1.25});
  ReportFigure f{.id = "curve", .title = "A curve", .caption = "Its caption", .columns = {"x", "y"}};
  f.series.push_back({.name = "s", .points = {{0.0, 1.0}, {1.0, 2.0}}});
  f.panels = {{.x = 0, .y = 1, .x_label = "x", .y_label = "y"}};
  Report r{.title = "A <study>"};
  r.summary = {.id = "summary", .title = "Summary"};
  r.summary.paragraphs.push_back(html_paragraph("1 < 2 & so on"));
  r.sections.push_back({.id = "one", .title = "1. One", .tables = {t}, .figures = {f}});
  r.extra_files = {{"summary.json", "{}\n"}};
  return r;
}

TEST(HtmlReport, OnePageWithEscapedTextNavigationAndLocalLinksOnly) {
  const std::string html = report_html(small_report(), false);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<title>A &lt;study&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"#one\">1. One</a>"), std::string::npos);
  EXPECT_NE(html.find("<p>1 &lt; 2 &amp; so on</p>"), std::string::npos);
  EXPECT_NE(html.find("Speeds &amp; &lt;feeds&gt;"), std::string::npos);
  EXPECT_NE(html.find("href=\"tables/speeds.csv\""), std::string::npos);
  EXPECT_NE(html.find("href=\"figures/curve.csv\""), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);  // no figures rendered: no images linked
  EXPECT_EQ(html.find("http"), std::string::npos);  // nothing fetched
  EXPECT_NE(report_html(small_report(), true).find("<img src=\"figures/curve.svg\""), std::string::npos);
}

TEST(HtmlReport, WritesTablesFigureDataExtraFilesAndThePageLast) {
  const fs::path dir = test::scratch_folder("report") / "out";
  write_report(small_report(), dir, false);
  EXPECT_EQ(test::text_of(dir / "tables" / "speeds.csv"), "profile,travel_time\na,1.25\n");
  EXPECT_TRUE(fs::exists(dir / "figures" / "curve.csv"));
  EXPECT_EQ(test::text_of(dir / "summary.json"), "{}\n");
  EXPECT_EQ(test::text_of(dir / "index.html"), report_html(small_report(), false));
}

TEST(HtmlReport, DuplicateOrUnsafeIdsAreBugs) {
  Report twice = small_report();
  twice.sections.push_back(twice.sections.front());
  EXPECT_THROW(write_report(twice, fs::temp_directory_path() / "takt-never", false), std::logic_error);
  Report unsafe = small_report();
  unsafe.sections.front().tables.front().id = "../x";
  EXPECT_THROW(write_report(unsafe, fs::temp_directory_path() / "takt-never", false), std::logic_error);
  EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "takt-never"));
}

}  // namespace
}  // namespace takt
