#include "takt/design/response_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "takt/design/central_composite.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

// The paper's Table 1 with the labelling slip of rows 4–6 corrected (docs/method.md §4).
const std::vector<std::vector<double>> kRuns = {
    {1, -1, -1},  {1, 1, 1},    {0, 0, 0},  {1.4, 0, 0}, {0, 0, -1.4}, {0, 0, 0},   {0, 0, 0},
    {-1, -1, 1},  {0, -1.4, 0}, {-1, 1, 1}, {-1, 1, -1}, {1, -1, 1},   {0, 0, 0},   {0, 1.4, 0},
    {-1, -1, -1}, {0, 0, 1.4},  {1, 1, -1}, {0, 0, 0},   {0, 0, 0},    {-1.4, 0, 0}};
const std::vector<double> kJerk = {5281.4, 17454.2, 3588.0,  9714.3, 4646.3, 3588.0, 3588.0,
                                   5272.8, 4089.1,  5200.0,  4298.4, 4156.7, 3588.0, 10922.3,
                                   3786.4, 2787.4,  23117.3, 3588.0, 3588.0, 6093.8};

// The paper rounds its coefficients to units and its R² to 0.01 %; its sums of squares come from
// responses it printed rounded to 0.1, which moves each by up to ~3 parts in 10⁶ of the total.
constexpr double kSumOfSquares = 3e-6 * 522340047;
constexpr double kCoefficientRounding = 0.5;
constexpr double kPercentRounding = 0.005;

double coefficient(const ResponseSurface& s, const std::string& name) {
  for (size_t j = 0; j < s.terms.size(); ++j) {
    if (s.terms[j].name() == name) return s.coefficients[j];
  }
  return NAN;
}

const AnovaRow& anova(const ResponseSurface& s, const std::string& name) {
  for (const AnovaRow& r : s.anova) {
    if (r.term == name) return r;
  }
  static const AnovaRow kMissing{"missing", 0, NAN, NAN, NAN, NAN};
  return kMissing;
}

TEST(CentralComposite, PaperDesignHasTwentyRuns) {
  const auto runs = CentralCompositeDesign{3, 1.4, 6}.points();
  ASSERT_EQ(runs.size(), 20u);
  // Every run of the paper's Table 1 is in the design, with the right multiplicity.
  for (const auto& run : kRuns) {
    const auto count = [&](const auto& set) { return std::count(set.begin(), set.end(), run); };
    EXPECT_EQ(count(runs), count(kRuns));
  }
}

TEST(ResponseSurface, FullQuadraticReproducesEquation9AndTable2) {
  const ResponseSurface s = fit_response_surface(kRuns, kJerk);
  const std::pair<const char*, double> eq9[] = {
      {"1", 3475},    {"z1", 3064},  {"z2", 3451},    {"z3", -587},     {"z1^2", 2425},
      {"z2^2", 2222}, {"z3^2", 289}, {"z1*z2", 3837}, {"z1*z3", -1147}, {"z2*z3", -640}};
  for (const auto& [name, value] : eq9)
    EXPECT_NEAR(coefficient(s, name), value, kCoefficientRounding) << name;
  EXPECT_NEAR(s.r2, 0.9480, kPercentRounding / 100 + 5e-5);
  EXPECT_NEAR(s.adj_r2, 0.9011, kPercentRounding / 100 + 5e-5);
  EXPECT_NEAR(s.pred_r2, 0.5855, kPercentRounding / 100 + 5e-5);
}

TEST(ResponseSurface, AnovaReproducesTable3) {
  const ResponseSurface s = fit_response_surface(kRuns, kJerk);
  // Table 3 (F to 0.01, p to 0.001).
  EXPECT_NEAR(anova(s, "model").adj_ss, 495157351, kSumOfSquares);
  EXPECT_EQ(anova(s, "model").df, 9);
  EXPECT_NEAR(anova(s, "linear").adj_ss, 257988465, kSumOfSquares);
  EXPECT_NEAR(anova(s, "z1").adj_ss, 111892584, kSumOfSquares);
  EXPECT_NEAR(anova(s, "z2").f, 52.23, 0.005);
  EXPECT_NEAR(anova(s, "z3").p, 0.247, 0.0005);
  EXPECT_NEAR(anova(s, "square").adj_ss, 105596689, kSumOfSquares);
  EXPECT_NEAR(anova(s, "z3^2").p, 0.622, 0.0005);
  EXPECT_NEAR(anova(s, "interaction").f, 16.13, 0.005);
  EXPECT_NEAR(anova(s, "z1*z3").p, 0.077, 0.0005);
  EXPECT_NEAR(anova(s, "error").adj_ss, 27182697, kSumOfSquares);
  EXPECT_EQ(anova(s, "error").df, 10);
  EXPECT_NEAR(anova(s, "total").adj_ss, 522340047, kSumOfSquares);
}

TEST(ResponseSurface, PoolingReproducesEquation10AndTable4) {
  const ResponseSurface s = pool_response_surface(kRuns, kJerk);
  ASSERT_EQ(s.dropped, (std::vector<std::string>{"z3^2", "z2*z3"}));
  const std::pair<const char*, double> eq10[] = {{"1", 3615},     {"z1", 3064},    {"z2", 3451},
                                                 {"z3", -587},    {"z1^2", 2453},  {"z2^2", 2249},
                                                 {"z1*z2", 3837}, {"z1*z3", -1147}};
  ASSERT_EQ(s.terms.size(), 8u);
  for (const auto& [name, value] : eq10)
    EXPECT_NEAR(coefficient(s, name), value, kCoefficientRounding) << name;
  EXPECT_NEAR(s.r2, 0.9403, kPercentRounding / 100 + 5e-5);
  EXPECT_NEAR(s.adj_r2, 0.9055, kPercentRounding / 100 + 5e-5);
  EXPECT_NEAR(s.pred_r2, 0.7155, kPercentRounding / 100 + 5e-5);
  EXPECT_NEAR(anova(s, "model").adj_ss, 491174282, kSumOfSquares);
  EXPECT_NEAR(anova(s, "z1*z3").p, 0.067, 0.0005);
  EXPECT_EQ(anova(s, "error").df, 12);
}

TEST(ResponseSurface, ExactQuadraticDataIsFitExactly) {
  const auto runs = CentralCompositeDesign{2, std::sqrt(2.0), 3}.points();
  std::vector<double> y;
  for (const auto& z : runs) y.push_back(1.0 - 2.0 * z[0] + 0.5 * z[1] + 3.0 * z[0] * z[0] - z[0] * z[1]);
  const ResponseSurface s = fit_response_surface(runs, y);
  EXPECT_NEAR(coefficient(s, "1"), 1.0, 1e-12);
  EXPECT_NEAR(coefficient(s, "z1"), -2.0, 1e-12);
  EXPECT_NEAR(coefficient(s, "z2^2"), 0.0, 1e-12);
  EXPECT_NEAR(coefficient(s, "z1*z2"), -1.0, 1e-12);
  EXPECT_NEAR(s.r2, 1.0, 1e-12);
  const std::vector<double> at = {0.3, -0.7};
  EXPECT_NEAR(s.predict(at), 1.0 - 0.6 - 0.35 + 0.27 + 0.21, 1e-12);
}

TEST(ResponseSurface, RejectsTooFewRunsAndMismatchedSizes) {
  const std::vector<std::vector<double>> runs = {{0.0}, {1.0}, {-1.0}};
  const std::vector<double> y2 = {1.0, 2.0};
  EXPECT_THROW((void)fit_response_surface(runs, y2), InputError);
  const std::vector<double> y3 = {1.0, 2.0, 3.0};
  EXPECT_THROW((void)fit_response_surface(runs, y3), InputError);  // 3 terms need > 3 runs
}

}  // namespace
}  // namespace takt
