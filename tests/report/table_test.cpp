#include "takt/report/table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "takt/io/csv_table.hpp"

namespace takt {
namespace {

ReportTable sample_table() {
  ReportTable t{.id = "t", .title = "A <table> & more"};
  t.columns = {"name", "value", "note"};
  t.add_row({"plain", 0.1, std::monostate{}});
  t.add_row({"with, comma", 1.0 / 3.0, "say \"hi\""});
  return t;
}

TEST(ReportTable, CsvQuotesTextAndRoundTripsNumbers) {
  const std::string csv = table_csv(sample_table());
  EXPECT_EQ(csv, "name,value,note\nplain,0.1,\n\"with, comma\",0.3333333333333333,\"say \"\"hi\"\"\"\n");
  // The numbers read back exactly.
  const double third = std::stod("0.3333333333333333");
  EXPECT_EQ(third, 1.0 / 3.0);
}

TEST(ReportTable, RowsMustFitTheColumns) {
  ReportTable t = sample_table();
  EXPECT_THROW(t.add_row({"short"}), std::logic_error);
  EXPECT_EQ(t.column("note"), 2u);
  EXPECT_THROW((void)t.column("missing"), std::logic_error);
}

TEST(ReportTable, HtmlEscapesAndLinksItsCsv) {
  const std::string html = table_html(sample_table(), 4);
  EXPECT_NE(html.find("A &lt;table&gt; &amp; more"), std::string::npos);
  EXPECT_NE(html.find("href=\"tables/t.csv\""), std::string::npos);
  EXPECT_NE(html.find("<td>0.3333</td>"), std::string::npos);
  EXPECT_NE(html.find("say &quot;hi&quot;"), std::string::npos);
  EXPECT_NE(html.find("class=\"empty\""), std::string::npos);
}

TEST(ReportTable, PageShowsHeadingsAndCsvKeepsNames) {
  ReportTable t{.id = "t", .title = "T", .columns = {"travel_time", "peak_jerk"}};
  t.add_row({1.5, 2.0});
  EXPECT_NE(table_html(t).find("<th>travel_time</th>"), std::string::npos);  // no headings: the names
  t.headings = {"travel time [s]", "peak jerk [mm/s³]"};
  const std::string html = table_html(t);
  EXPECT_NE(html.find("<th>travel time [s]</th><th>peak jerk [mm/s³]</th>"), std::string::npos);
  EXPECT_EQ(html.find("travel_time"), std::string::npos);
  EXPECT_EQ(table_csv(t).substr(0, table_csv(t).find('\n')), "travel_time,peak_jerk");
  t.headings.pop_back();
  EXPECT_THROW((void)table_html(t), std::logic_error);
}

TEST(ReportTable, SignificantDigits) {
  EXPECT_EQ(format_significant(1926.355688, 5), "1926.4");
  EXPECT_EQ(format_significant(2.0, 5), "2");
  EXPECT_EQ(format_significant(-0.0123456, 3), "-0.0123");
  EXPECT_EQ(format_significant(4.2822e-05, 3), "4.28e-05");
  EXPECT_EQ(format_significant(1.614e6, 4), "1614000");
  EXPECT_EQ(format_significant(0.0, 4), "0");
  EXPECT_EQ(cell(std::nullopt).index(), 0u);
  EXPECT_EQ(cell(std::nan("")).index(), 0u);
  EXPECT_EQ(std::get<double>(cell(2.5)), 2.5);
}

}  // namespace
}  // namespace takt
