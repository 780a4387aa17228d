#pragma once

#include <span>
#include <string>
#include <vector>

namespace takt {

/// One term of a quadratic response surface: the product of factors a and b (0-based), with b < 0
/// for a main effect and a < 0 for the intercept; a == b is a square.
struct ModelTerm {
  int a = -1;
  int b = -1;
  [[nodiscard]] bool intercept() const { return a < 0; }
  [[nodiscard]] bool linear() const { return a >= 0 && b < 0; }
  [[nodiscard]] bool square() const { return a >= 0 && a == b; }
  [[nodiscard]] bool interaction() const { return a >= 0 && b >= 0 && a != b; }
  [[nodiscard]] bool contains(int factor) const { return a == factor || b == factor; }
  /// "1", "z1", "z1^2", "z1*z2" (factors numbered from 1).
  [[nodiscard]] std::string name() const;
  [[nodiscard]] double value(std::span<const double> z) const;
};

/// 1, z1 … zk, z1² … zk², z1z2, z1z3, …, z(k−1)zk: the full quadratic model (paper Eq 8).
[[nodiscard]] std::vector<ModelTerm> full_quadratic_terms(int factors);

/// One row of the analysis of variance. Groups ("model", "linear", "square", "interaction") and
/// single terms carry their adjusted (type III) sum of squares: the rise in the residual sum of
/// squares when they alone leave the model. F and p are NaN where the error has no degrees of
/// freedom.
struct AnovaRow {
  std::string term;
  int df = 0;
  double adj_ss = 0.0;
  double adj_ms = 0.0;
  double f = 0.0;
  double p = 0.0;
};

/// A least-squares quadratic response surface with its fit statistics (paper Tables 2–4).
struct ResponseSurface {
  int factors = 0;
  std::vector<ModelTerm> terms;
  std::vector<double> coefficients;
  double r2 = 0.0;
  double adj_r2 = 0.0;
  double pred_r2 = 0.0;  ///< 1 − PRESS/SST (leave-one-out)
  std::vector<AnovaRow> anova;
  std::vector<std::string> dropped;  ///< terms pooled into the error, in order

  [[nodiscard]] double predict(std::span<const double> z) const;
};

/// Fits `terms` (the full quadratic when empty) to runs z (n rows of k coded factors) and responses
/// y. Throws InputError when the sizes disagree or the runs cannot determine every term.
[[nodiscard]] ResponseSurface fit_response_surface(const std::vector<std::vector<double>>& z,
                                                   std::span<const double> y,
                                                   std::vector<ModelTerm> terms = {});

/// The paper's pooling (§2.2.2): from the full quadratic, drop the least significant term (largest
/// p) while the predicted R² improves, keeping the model hierarchical: a main effect stays while a
/// square or interaction containing it stays.
[[nodiscard]] ResponseSurface pool_response_surface(const std::vector<std::vector<double>>& z,
                                                    std::span<const double> y);

}  // namespace takt
