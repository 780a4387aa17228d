// Sweep files against their base file, the cases they make and the case files (docs/sweep-spec.md);
// the expectations are worked out here from the files' text, not read from the code under test.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "support/files.hpp"
#include "support/input_error.hpp"
#include "takt/sweep/case_file.hpp"
#include "takt/sweep/sweep_cases.hpp"
#include "takt/sweep/sweep_run.hpp"
#include "takt/sweep/sweep_spec.hpp"

namespace takt {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = TAKT_EXAMPLES_DIR;

// A sweep file next to a copy of examples/cell.toml (and of the design spec), in a folder of its own.
fs::path sweep_file(const std::string& name, const std::string& text) {
  const fs::path dir = test::scratch_folder("sweep-" + name);
  fs::copy_file(kExamples / "cell.toml", dir / "cell.toml", fs::copy_options::overwrite_existing);
  fs::copy_file(kExamples / "design_time_optimal.toml", dir / "design.toml",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "sweep.toml") << text;
  return dir / "sweep.toml";
}

SweepSpec sweep_of(const std::string& name, const std::string& text) {
  return load_sweep_spec(sweep_file(name, text));
}

constexpr const char* kCycleHead = "kind = \"sweep\"\nbase = \"cell.toml\"\ncommand = \"cycle\"\n";

double as_number(const SweepValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  return double(std::get<long long>(v));
}

TEST(SweepFile, AGridIsEveryCombinationWithTheFirstKeySlowest) {
  const SweepSpec spec =
      sweep_of("grid", std::string(kCycleHead) +
                           "[[vary]]\nkey = \"station.aligner.theta\"\nvalues = [1.0, 2.0, 3.0]\n"
                           "[[vary]]\nkey = \"station.chamber.radius\"\nrange = [600.0, 700.0]\ncount = 5\n");
  const std::vector<SweepCase> cases = sweep_cases(spec);
  ASSERT_EQ(cases.size(), 15u);
  for (std::size_t n = 0; n < cases.size(); ++n) {
    EXPECT_EQ(cases[n].index, int(n));
    EXPECT_EQ(as_number(cases[n].values[0]), 1.0 + double(n / 5));
    EXPECT_DOUBLE_EQ(as_number(cases[n].values[1]), 600.0 + 25.0 * double(n % 5));  // ends included
  }
  EXPECT_EQ(as_number(cases[4].values[1]), 700.0);  // the high end exactly
  EXPECT_EQ(spec.plot, "wafers_per_hour");          // the command's headline figure
  EXPECT_EQ(case_name(7), "0007");
  EXPECT_EQ(case_name(12345), "12345");
}

TEST(SweepFile, ALatinHypercubeUsesEachStratumOnceAndFollowsItsSeed) {
  const auto text = [](int seed) {
    return std::string(kCycleHead) +
           "[sampling]\nkind = \"latin-hypercube\"\ncount = 40\nseed = " + std::to_string(seed) +
           "\n[[vary]]\nkey = \"station.aligner.theta\"\nrange = [1.0, 2.0]\n"
           "[[vary]]\nkey = \"robot.axis.r.limits.velocity\"\nrange = [600.0, 1000.0]\n";
  };
  const std::vector<SweepCase> a = sweep_cases(sweep_of("lhs1", text(1)));
  const std::vector<SweepCase> again = sweep_cases(sweep_of("lhs1b", text(1)));
  const std::vector<SweepCase> other = sweep_cases(sweep_of("lhs2", text(2)));
  ASSERT_EQ(a.size(), 40u);
  const std::pair<double, double> ranges[] = {{1.0, 2.0}, {600.0, 1000.0}};
  for (std::size_t axis = 0; axis < 2; ++axis) {
    std::set<int> strata;
    for (const SweepCase& c : a) {
      const double x = as_number(c.values[axis]);
      EXPECT_GE(x, ranges[axis].first);
      EXPECT_LT(x, ranges[axis].second);
      strata.insert(
          int(std::floor((x - ranges[axis].first) / (ranges[axis].second - ranges[axis].first) * 40.0)));
    }
    EXPECT_EQ(strata.size(), 40u) << "axis " << axis;  // each of the 40 strata once
  }
  for (std::size_t n = 0; n < a.size(); ++n) EXPECT_EQ(a[n].values, again[n].values);
  EXPECT_NE(a[0].values, other[0].values);
}

TEST(SweepFile, AnIntegerKeysGridIsWholeNumbersAndRefusesFractions) {
  const std::string head = "kind = \"sweep\"\nbase = \"design.toml\"\ncommand = \"design\"\n";
  const SweepSpec spec =
      sweep_of("int", head + "[[vary]]\nkey = \"optimizer.population\"\nrange = [8.0, 20.0]\ncount = 4\n");
  const std::vector<SweepCase> cases = sweep_cases(spec);
  ASSERT_EQ(cases.size(), 4u);
  const long long expected[] = {8, 12, 16, 20};
  for (std::size_t n = 0; n < 4; ++n) EXPECT_EQ(std::get<long long>(cases[n].values[0]), expected[n]);
  test::expect_input_error(
      [&] {
        (void)sweep_of("int2", head + "[[vary]]\nkey = \"optimizer.population\"\nvalues = [8, 12.5]\n");
      },
      {"vary[0].values[1]", "optimizer.population", "integer", "12.5"});
  test::expect_input_error(
      [&] {
        (void)sweep_of("int3",
                       head + "[[vary]]\nkey = \"optimizer.population\"\nrange = [8.5, 20.0]\ncount = 3\n");
      },
      {"vary[0].range", "whole"});
}

TEST(SweepFile, ACaseIsTheBaseTextWithItsValuesSet) {
  const SweepSpec spec =
      sweep_of("case", std::string(kCycleHead) +
                           "[[vary]]\nkey = \"station.chamber.radius\"\nvalues = [712.5]\n"
                           "[[vary]]\nkey = \"robot.mode.0.damping\"\nvalues = [0.03]\n"
                           "[[vary]]\nkey = \"wafer.friction_coefficient\"\nvalues = [0.3]\n");
  std::vector<BaseKey> keys;
  for (const SweepAxis& a : spec.vary) keys.push_back(a.key);
  const std::vector<SweepCase> cases = sweep_cases(spec);
  const std::string text = case_text(spec.base_text, keys, cases.at(0).values);
  const toml::table base = toml::parse(spec.base_text);
  const toml::table changed = toml::parse(text);
  // The stations are found by name; the mode by its index.
  EXPECT_EQ(changed["station"][2]["name"].value<std::string>(), "chamber");
  EXPECT_EQ(changed["station"][2]["radius"].value<double>(), 712.5);
  EXPECT_EQ(changed["robot"]["mode"][0]["damping"].value<double>(), 0.03);
  EXPECT_EQ(changed["wafer"]["friction_coefficient"].value<double>(), 0.3);
  // Everything else as it was, comments and all: the same lines but for the three.
  EXPECT_EQ(changed["station"][1]["radius"].value<double>(), base["station"][1]["radius"].value<double>());
  const auto lines = [](const std::string& s) { return std::count(s.begin(), s.end(), '\n'); };
  EXPECT_EQ(lines(text), lines(spec.base_text));
  EXPECT_NE(text.find("# A four-station work cell"), std::string::npos);
}

TEST(SweepFile, AKeyTheBaseLeavesAtItsDefaultGoesUnderItsTable) {
  const fs::path dir = test::scratch_folder("sweep-default-key");
  // A copy of the cell without the aligner's process_time (its default is 0).
  std::string cell = test::text_of(kExamples / "cell.toml");
  const std::size_t at = cell.find("process_time = 2.0");
  ASSERT_NE(at, std::string::npos);
  cell.erase(at, cell.find('\n', at) + 1 - at);
  std::ofstream(dir / "cell.toml") << cell;
  std::ofstream(dir / "sweep.toml")
      << std::string(kCycleHead) + "[[vary]]\nkey = \"station.aligner.process_time\"\nvalues = [3.5]\n";
  const SweepSpec missing = load_sweep_spec(dir / "sweep.toml");
  ASSERT_EQ(missing.base_text, cell);
  const std::string text = case_text(missing.base_text, std::span<const BaseKey>(&missing.vary[0].key, 1),
                                     sweep_cases(missing)[0].values);
  EXPECT_EQ(toml::parse(text)["station"][1]["process_time"].value<double>(), 3.5);
  EXPECT_FALSE(toml::parse(cell)["station"][1]["process_time"]);
}

TEST(SweepFile, BadSweepFilesNameTheirKey) {
  const std::string vary = "[[vary]]\nkey = \"station.aligner.theta\"\nvalues = [1.0]\n";
  const auto refused = [&](const std::string& name, const std::string& text,
                           std::initializer_list<std::string_view> pieces) {
    SCOPED_TRACE(name);
    test::expect_input_error([&] { (void)sweep_of(name, text); }, pieces);
  };
  refused("unknown-key", std::string(kCycleHead) + "colour = 1\n" + vary,
          {"sweep.toml", "unknown key 'colour'"});
  refused("unknown-base-key",
          std::string(kCycleHead) + "[[vary]]\nkey = \"station.aligner.thta\"\nvalues = [1.0]\n",
          {"vary[0].key", "station.aligner.thta", "not a key of the base file's format"});
  refused("no-station", std::string(kCycleHead) + "[[vary]]\nkey = \"station.etch.theta\"\nvalues = [1.0]\n",
          {"vary[0].key", "no station named or numbered etch"});
  refused("no-table", std::string(kCycleHead) + "[[vary]]\nkey = \"robot.arm.speed\"\nvalues = [1.0]\n",
          {"vary[0].key", "no table robot.arm"});
  refused("string-for-number",
          std::string(kCycleHead) + "[[vary]]\nkey = \"station.aligner.theta\"\nvalues = [\"east\"]\n",
          {"vary[0].values[0]", "takes a number"});
  refused("number-for-string",
          std::string(kCycleHead) + "[[vary]]\nkey = \"station.aligner.name\"\nvalues = [2.0]\n",
          {"vary[0].values[0]", "takes a string"});
  refused(
      "empty-range",
      std::string(kCycleHead) + "[[vary]]\nkey = \"station.aligner.theta\"\nrange = [2.0, 2.0]\ncount = 3\n",
      {"vary[0].range", "empty"});
  refused(
      "count-0",
      std::string(kCycleHead) + "[[vary]]\nkey = \"station.aligner.theta\"\nrange = [1.0, 2.0]\ncount = 0\n",
      {"vary[0].count"});
  refused("lhs-count-0",
          std::string(kCycleHead) + "[sampling]\nkind = \"latin-hypercube\"\ncount = 0\n" +
              "[[vary]]\nkey = \"station.aligner.theta\"\nrange = [1.0, 2.0]\n",
          {"sampling.count"});
  refused("lhs-values",
          std::string(kCycleHead) + "[sampling]\nkind = \"latin-hypercube\"\ncount = 3\n" + vary,
          {"vary[0].values", "range only"});
  refused("no-base", "kind = \"sweep\"\nbase = \"nowhere.toml\"\ncommand = \"cycle\"\n" + vary,
          {"base", "nowhere.toml", "does not exist"});
  refused("command", "kind = \"sweep\"\nbase = \"cell.toml\"\ncommand = \"dance\"\n" + vary,
          {"command", "cycle"});
  refused("out-arg", std::string(kCycleHead) + "args = { out = \"x\" }\n" + vary, {"args.out"});
  refused("twice", std::string(kCycleHead) + vary + vary, {"vary[1].key", "varied already"});
}

TEST(SweepFile, ValuesAreWrittenAsTomlThatReadsBackExactly) {
  for (const double x : {1.5707963267948966, 600.0, 1e-7, -3.25e12}) {
    const toml::table t = toml::parse("x = " + toml_literal(x));
    EXPECT_EQ(t["x"].value<double>(), x);
    EXPECT_TRUE(t["x"].is_floating_point());
  }
  EXPECT_EQ(
      toml::parse("x = " + toml_literal(SweepValue(std::string("a \"b\" \\ c"))))["x"].value<std::string>(),
      "a \"b\" \\ c");
  EXPECT_EQ(toml::parse("x = " + toml_literal(SweepValue(std::string("tab\tline\nbell\x07 é"))))["x"]
                .value<std::string>(),
            "tab\tline\nbell\x07 é");
  EXPECT_EQ(toml::parse("x = " + toml_literal(SweepValue(42LL)))["x"].value<long long>(), 42);
}

}  // namespace
}  // namespace takt

namespace takt {
namespace {

TEST(SweepFile, EachCaseNamesTheBasesFilesFromItsOwnFolder) {
  // examples/design_shaped.toml names its robot file relative to itself.
  const fs::path dir = test::scratch_folder("sweep-file-keys");
  fs::create_directories(dir / "specs");
  fs::copy_file(kExamples / "design_shaped.toml", dir / "specs" / "design.toml",
                fs::copy_options::overwrite_existing);
  fs::copy_file(kExamples / "robot_3s_window.toml", dir / "specs" / "robot_3s_window.toml",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "sweep.toml")
      << "kind = \"sweep\"\nbase = \"specs/design.toml\"\ncommand = \"design\"\n"
         "[[vary]]\nkey = \"optimizer.seed\"\nvalues = [1, 2]\n";
  const SweepSpec spec = load_sweep_spec(dir / "sweep.toml");
  const SweepPlan plan = prepare_sweep(spec, dir / "out", "takt");
  ASSERT_EQ(plan.runs.size(), 2u);
  const toml::table base = toml::parse_file((dir / "specs" / "design.toml").string());
  const auto named = [](const toml::table& t) {
    const auto top = t["robot"].value<std::string>();
    return top ? *top : t["optimizer"]["robot"].value<std::string>().value_or("");
  };
  ASSERT_FALSE(named(base).empty());
  for (const CaseRun& run : plan.runs) {
    const toml::table c = toml::parse_file(run.file.string());
    EXPECT_TRUE(fs::equivalent(run.folder / named(c), dir / "specs" / named(base))) << named(c);
    EXPECT_FALSE(fs::path(named(c)).is_absolute());
  }
}

}  // namespace
}  // namespace takt
