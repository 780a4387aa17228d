#include "takt/io/toml_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"

namespace takt {
namespace {

using ::testing::HasSubstr;

enum class Colour { kRed, kGreen, kBlue, kGrey };
constexpr Choices<Colour, 2> kTwo{{{"red", Colour::kRed}, {"green", Colour::kGreen}}};
constexpr Choices<Colour, 4> kFour{
    {{"red", Colour::kRed}, {"green", Colour::kGreen}, {"blue", Colour::kBlue}, {"grey", Colour::kGrey}}};

// Runs read(root of `text`) and returns the InputError's message, "" when it throws none.
template <class Read>
std::string error_of(const std::string& text, Read read) {
  return test::input_error_of(
      [&] { (void)read_toml(text, "f.toml", [&](TomlReader& r) { return read(r); }); });
}

TEST(TomlReader, ReadsNumbersIntegersStringsAndTables) {
  const auto value =
      read_toml("a = 1.5\nn = 3\ns = \"x\"\nv = [1, 2.5]\n[t]\nb = 2\n", "f.toml", [](TomlReader& r) {
        auto t = r.table("t");
        const double b = t->number("b");
        t->reject_unknown("", {"b"});
        const double sum = r.number("a") + double(r.integer("n")) + r.numbers("v")[1] + b;
        const std::string s = r.string("s");
        EXPECT_FALSE(r.table("absent").has_value());
        EXPECT_FALSE(r.optional_number("absent").has_value());
        r.reject_unknown("", {"a", "n", "s", "v", "t"});
        return std::pair{sum, s};
      });
  EXPECT_EQ(value.first, 1.5 + 3 + 2.5 + 2);  // an integer counts as a number
  EXPECT_EQ(value.second, "x");
}

TEST(TomlReader, MessagesNameTheFileTheDottedKeyAndTheRule) {
  const auto number_of = [](const char* key) { return [key](TomlReader& r) { return r.number(key); }; };
  EXPECT_EQ(error_of("", number_of("a")), "f.toml: a is missing (a number is required)");
  EXPECT_THAT(error_of("a = \"x\"", number_of("a")), HasSubstr("f.toml: a must be a number (got a string)"));
  EXPECT_THAT(error_of("a = nan", number_of("a")), HasSubstr("a must be a finite number (got nan)"));
  EXPECT_THAT(error_of("[t]\nb = inf", [](TomlReader& r) { return r.table("t")->number("b"); }),
              HasSubstr("t.b must be a finite number"));
  EXPECT_THAT(error_of("a = [", number_of("a")), HasSubstr("f.toml:1:"));
  EXPECT_THAT(error_of("a = [", number_of("a")), HasSubstr("TOML syntax error"));
}

TEST(TomlReader, UnknownKeysAreErrorsThatListTheAllowedOnes) {
  const auto read = [](const char* context) {
    return [context](TomlReader& r) {
      (void)r.optional_number("a");
      r.reject_unknown(context, {"a", "b"});
      return 0;
    };
  };
  EXPECT_EQ(error_of("a = 1\nc = 2\n", read("")), "f.toml: unknown key 'c' (allowed: a, b)");
  EXPECT_EQ(error_of("c = 2\n", read("in a test")), "f.toml: unknown key 'c' in a test (allowed: a, b)");
  EXPECT_EQ(error_of("a = 1\n", read("")), "");
}

TEST(TomlReader, ReadingAKeyOutsideTheAllowedListIsABug) {
  EXPECT_THROW((void)read_toml("z = 1\n", "f.toml",
                               [](TomlReader& r) {
                                 (void)r.number("z");
                                 r.reject_unknown("", {"a"});
                                 return 0;
                               }),
               std::logic_error);
}

TEST(TomlReader, ChoicesGiveValuesAndWordTheirMessages) {
  const auto colour = [](const auto& choices) {
    return [&choices](TomlReader& r) { return r.choice("c", choices); };
  };
  EXPECT_EQ(read_toml("c = \"green\"", "f.toml", colour(kTwo)), Colour::kGreen);
  EXPECT_EQ(error_of("c = \"pink\"", colour(kTwo)), "f.toml: c must be \"red\" or \"green\" (got \"pink\")");
  EXPECT_EQ(error_of("c = \"pink\"", colour(kFour)),
            "f.toml: c must be one of red, green, blue, grey (got \"pink\")");
  EXPECT_EQ(name_of(kFour, Colour::kBlue), "blue");
  EXPECT_FALSE(value_of(kTwo, "blue").has_value());
  constexpr Choices<Colour, 3> kThree{
      {{"red", Colour::kRed}, {"green", Colour::kGreen}, {"blue", Colour::kBlue}}};
  EXPECT_EQ(allowed_names(kThree), "\"red\", \"green\" or \"blue\"");
}

TEST(TomlReader, TablesArraysMustHoldTables) {
  EXPECT_THAT(error_of("m = [1, 2]", [](TomlReader& r) { return r.tables("m").size(); }), HasSubstr("m"));
  EXPECT_EQ(
      read_toml("[[m]]\na = 1\n[[m]]\na = 2\n", "f.toml", [](TomlReader& r) { return r.tables("m").size(); }),
      2u);
}

TEST(TomlReader, ReadTextFileNamesAMissingFile) {
  EXPECT_THAT(test::input_error_of([] { (void)read_text_file("/nonexistent/x.toml"); }),
              HasSubstr("/nonexistent/x.toml"));
}

}  // namespace
}  // namespace takt
