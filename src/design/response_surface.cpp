#include "takt/design/response_surface.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/distributions/fisher_f.hpp>
#include <cmath>
#include <limits>

#include "takt/error.hpp"

namespace takt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A leverage this close to 1 leaves a run unpredictable from the others: PRESS is undefined.
constexpr double kFullLeverage = 1.0 - 1e-12;

struct LeastSquares {
  Eigen::VectorXd beta;
  double sse = 0.0;
  Eigen::VectorXd residuals;
  Eigen::VectorXd leverage;
};

Eigen::MatrixXd design_matrix(const std::vector<std::vector<double>>& z,
                              const std::vector<ModelTerm>& terms) {
  Eigen::MatrixXd x(Eigen::Index(z.size()), Eigen::Index(terms.size()));
  for (size_t i = 0; i < z.size(); ++i) {
    for (size_t j = 0; j < terms.size(); ++j) x(Eigen::Index(i), Eigen::Index(j)) = terms[j].value(z[i]);
  }
  return x;
}

LeastSquares solve(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, bool with_leverage) {
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < x.cols()) {
    throw InputError("the runs cannot determine all " + std::to_string(x.cols()) + " model terms (rank " +
                     std::to_string(qr.rank()) + "): add runs or drop terms");
  }
  LeastSquares ls;
  ls.beta = qr.solve(y);
  ls.residuals = y - x * ls.beta;
  ls.sse = ls.residuals.squaredNorm();
  if (with_leverage) {
    // h_ii = ‖row i of Q₁‖² with Q₁ the first p columns of Q: the diagonal of the hat matrix.
    const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(x.rows(), x.cols());
    ls.leverage = q.rowwise().squaredNorm();
  }
  return ls;
}

// SSE with the given columns left out.
double sse_without(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                   const std::vector<Eigen::Index>& drop) {
  Eigen::MatrixXd reduced(x.rows(), x.cols() - Eigen::Index(drop.size()));
  Eigen::Index c = 0;
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    if (std::find(drop.begin(), drop.end(), j) == drop.end()) reduced.col(c++) = x.col(j);
  }
  return solve(reduced, y, false).sse;
}

}  // namespace

std::string ModelTerm::name() const {
  if (intercept()) return "1";
  std::string s(1, 'z');
  s += std::to_string(a + 1);
  if (square()) s += "^2";
  if (interaction()) {
    s += "*z";
    s += std::to_string(b + 1);
  }
  return s;
}

double ModelTerm::value(std::span<const double> z) const {
  if (intercept()) return 1.0;
  if (linear()) return z[size_t(a)];
  return z[size_t(a)] * z[size_t(b)];
}

std::vector<ModelTerm> full_quadratic_terms(int factors) {
  std::vector<ModelTerm> terms = {{}};
  for (int i = 0; i < factors; ++i) terms.push_back({i, -1});
  for (int i = 0; i < factors; ++i) terms.push_back({i, i});
  for (int i = 0; i < factors; ++i) {
    for (int j = i + 1; j < factors; ++j) terms.push_back({i, j});
  }
  return terms;
}

double ResponseSurface::predict(std::span<const double> z) const {
  double y = 0.0;
  for (size_t j = 0; j < terms.size(); ++j) y += coefficients[j] * terms[j].value(z);
  return y;
}

ResponseSurface fit_response_surface(const std::vector<std::vector<double>>& z, std::span<const double> y,
                                     std::vector<ModelTerm> terms) {
  if (z.empty()) throw InputError("no runs to fit");
  if (z.size() != y.size()) {
    throw InputError("runs and responses differ in number (" + std::to_string(z.size()) + " vs " +
                     std::to_string(y.size()) + ")");
  }
  const int k = int(z.front().size());
  for (const auto& row : z) {
    if (int(row.size()) != k) throw InputError("every run must have " + std::to_string(k) + " factors");
  }
  if (terms.empty()) terms = full_quadratic_terms(k);
  for (const ModelTerm& t : terms) {
    if (t.a >= k || t.b >= k)
      throw InputError("term " + t.name() + " names a factor beyond z" + std::to_string(k));
  }
  const auto n = Eigen::Index(z.size());
  const auto p = Eigen::Index(terms.size());
  if (n <= p) {
    throw InputError("a model of " + std::to_string(p) + " terms needs more than " + std::to_string(p) +
                     " runs (got " + std::to_string(n) + ")");
  }
  const Eigen::MatrixXd x = design_matrix(z, terms);
  const Eigen::VectorXd yv = Eigen::Map<const Eigen::VectorXd>(y.data(), n);
  const LeastSquares fit = solve(x, yv, true);

  ResponseSurface s;
  s.factors = k;
  s.terms = terms;
  s.coefficients.assign(fit.beta.data(), fit.beta.data() + p);
  const double sst = (yv.array() - yv.mean()).square().sum();
  const auto df_error = int(n - p);
  const double mse = fit.sse / df_error;
  s.r2 = 1.0 - fit.sse / sst;
  s.adj_r2 = 1.0 - mse / (sst / double(n - 1));
  double press = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h = fit.leverage[i];
    press = h >= kFullLeverage ? std::numeric_limits<double>::infinity()
                               : press + std::pow(fit.residuals[i] / (1.0 - h), 2);
  }
  s.pred_r2 = 1.0 - press / sst;

  auto row = [&](std::string name, int df, double ss) {
    AnovaRow r{std::move(name), df, ss, ss / df, kNaN, kNaN};
    r.f = r.adj_ms / mse;
    if (std::isfinite(r.f) && r.f >= 0.0) {
      r.p = boost::math::cdf(boost::math::complement(boost::math::fisher_f(df, df_error), r.f));
    }
    return r;
  };
  auto group = [&](auto member) {
    std::vector<Eigen::Index> columns;
    for (Eigen::Index j = 0; j < p; ++j) {
      if (member(terms[size_t(j)])) columns.push_back(j);
    }
    return columns;
  };
  const auto model_columns = group([](const ModelTerm& t) { return !t.intercept(); });
  if (!model_columns.empty()) s.anova.push_back(row("model", int(model_columns.size()), sst - fit.sse));
  const std::pair<const char*, bool (ModelTerm::*)() const> kinds[] = {
      {"linear", &ModelTerm::linear},
      {"square", &ModelTerm::square},
      {"interaction", &ModelTerm::interaction}};
  for (const auto& [label, is_kind] : kinds) {
    const auto member = is_kind;  // a lambda may not capture a structured binding before clang 16
    const auto columns = group([member](const ModelTerm& t) { return (t.*member)(); });
    if (columns.empty()) continue;
    s.anova.push_back(row(label, int(columns.size()), sse_without(x, yv, columns) - fit.sse));
    for (const Eigen::Index j : columns) {
      s.anova.push_back(row(terms[size_t(j)].name(), 1, sse_without(x, yv, {j}) - fit.sse));
    }
  }
  s.anova.push_back({"error", df_error, fit.sse, mse, kNaN, kNaN});
  s.anova.push_back({"total", int(n - 1), sst, sst / double(n - 1), kNaN, kNaN});
  return s;
}

ResponseSurface pool_response_surface(const std::vector<std::vector<double>>& z, std::span<const double> y) {
  ResponseSurface best = fit_response_surface(z, y);
  std::vector<std::string> dropped;
  for (;;) {
    // The least significant term that hierarchy lets go.
    const ModelTerm* candidate = nullptr;
    double worst_p = -1.0;
    for (const ModelTerm& t : best.terms) {
      if (t.intercept()) continue;
      const bool needed =
          t.linear() && std::any_of(best.terms.begin(), best.terms.end(), [&](const ModelTerm& o) {
            return !o.linear() && !o.intercept() && o.contains(t.a);
          });
      if (needed) continue;
      const auto it = std::find_if(best.anova.begin(), best.anova.end(),
                                   [&](const AnovaRow& r) { return r.term == t.name(); });
      const double p = it != best.anova.end() && std::isfinite(it->p) ? it->p : -1.0;
      if (p > worst_p) {
        worst_p = p;
        candidate = &t;
      }
    }
    if (candidate == nullptr) break;
    std::vector<ModelTerm> fewer;
    for (const ModelTerm& t : best.terms) {
      if (&t != candidate) fewer.push_back(t);
    }
    ResponseSurface next = fit_response_surface(z, y, fewer);
    if (!(next.pred_r2 > best.pred_r2)) break;
    dropped.push_back(candidate->name());
    best = std::move(next);
  }
  best.dropped = dropped;
  return best;
}

}  // namespace takt
