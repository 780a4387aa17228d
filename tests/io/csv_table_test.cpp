#include "takt/io/csv_table.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

using ::testing::HasSubstr;

std::string csv_error_of(const std::string& text) {
  return test::input_error_of([&] { (void)parse_csv_table(text, "data.csv"); });
}

TEST(CsvTable, ReadsHeaderAndRowsWithSpacesAndCrLf) {
  const CsvTable t = parse_csv_table("z1, response\r\n1.5, -2e3\r\n\n0,4\n", "data.csv");
  ASSERT_EQ(t.columns, (std::vector<std::string>{"z1", "response"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], -2000.0);
  EXPECT_EQ(t.rows[1][0], 0.0);
}

TEST(CsvTable, ErrorsNameTheLineAndTheColumn) {
  EXPECT_THAT(csv_error_of(""), HasSubstr("data.csv: empty file"));
  EXPECT_THAT(csv_error_of("a,b\n"), HasSubstr("no data rows"));
  EXPECT_THAT(csv_error_of("a,b\n1,2\n3\n"), HasSubstr("data.csv:3: 1 values, the header has 2 columns"));
  EXPECT_THAT(csv_error_of("a,b\n1,x\n"), HasSubstr("data.csv:2: column b is not a finite number ('x')"));
  EXPECT_THAT(csv_error_of("a,b\n1,nan\n"), HasSubstr("column b is not a finite number"));
  EXPECT_THAT(csv_error_of("a,,b\n1,2,3\n"), HasSubstr("empty column name"));
}

}  // namespace
}  // namespace takt
