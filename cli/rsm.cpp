#include "rsm.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "takt/design/quintic_jerk_experiment.hpp"
#include "takt/design/response_surface.hpp"
#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/report/result_json.hpp"

namespace takt::cli {
namespace {

using Json = nlohmann::ordered_json;

// JSON has no NaN: an undefined statistic (no error degrees of freedom) is null.
Json number(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

Json to_json(const ResponseSurface& s, bool with_dropped) {
  Json m;
  m["terms"] = Json::array();
  for (const ModelTerm& t : s.terms) m["terms"].push_back(t.name());
  m["coefficients"] = s.coefficients;
  m["r2"] = number(s.r2);
  m["adj_r2"] = number(s.adj_r2);
  m["pred_r2"] = number(s.pred_r2);
  m["anova"] = Json::array();
  for (const AnovaRow& r : s.anova) {
    m["anova"].push_back({{"term", r.term},
                          {"df", r.df},
                          {"adj_ss", number(r.adj_ss)},
                          {"adj_ms", number(r.adj_ms)},
                          {"f", number(r.f)},
                          {"p", number(r.p)}});
  }
  if (with_dropped) m["dropped"] = s.dropped;
  return m;
}

Json fits(const std::vector<std::vector<double>>& z, const std::vector<double>& y) {
  return {{"full", to_json(fit_response_surface(z, y), false)},
          {"pooled", to_json(pool_response_surface(z, y), true)}};
}

int run_fit(const std::string& path) {
  const CsvTable table = read_csv_table(path);
  const size_t k = table.columns.size() - 1;
  for (size_t i = 0; i < k; ++i) {
    std::string expected(1, 'z');
    expected += std::to_string(i + 1);
    if (table.columns[i] != expected) {
      throw InputError(path + ": column " + std::to_string(i + 1) + " must be named z" +
                       std::to_string(i + 1) + " (got '" + table.columns[i] +
                       "'; columns are z1..zk, then response)");
    }
  }
  if (k == 0 || table.columns.back() != "response") {
    throw InputError(path + ": the last column must be named response (columns are z1..zk, then response)");
  }
  std::vector<std::vector<double>> z;
  std::vector<double> y;
  for (const auto& row : table.rows) {
    z.emplace_back(row.begin(), row.end() - 1);
    y.push_back(row.back());
  }
  try {
    std::cout << fits(z, y).dump(2) << '\n';
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  return 0;
}

int run_quintic_jerk(const std::string& out) {
  create_output_folder(out, "--out");
  const auto runs = quintic_jerk_experiment();
  std::string csv = "run,z1,z2,z3,x3,x4,x5,grid_peak_jerk,exact_peak_jerk\n";
  std::vector<std::vector<double>> z;
  std::vector<double> grid, exact;
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    append_csv_row(csv, {double(i + 1), r.coded[0], r.coded[1], r.coded[2], r.ratios[0], r.ratios[1],
                         r.ratios[2], r.grid_peak_jerk, r.exact_peak_jerk});
    z.push_back(r.coded);
    grid.push_back(r.grid_peak_jerk);
    exact.push_back(r.exact_peak_jerk);
  }
  const std::filesystem::path dir(out);
  // Everything is computed before the first file is written.
  const std::string grid_fit = fits(z, grid).dump(2) + "\n";
  const std::string exact_fit = fits(z, exact).dump(2) + "\n";
  write_file_atomically(dir / "table.csv", csv, "--out");
  write_file_atomically(dir / "fit_grid.json", grid_fit, "--out");
  write_file_atomically(dir / "fit_exact.json", exact_fit, "--out");
  std::cerr << "rsm quintic-jerk: " << runs.size() << " runs; wrote " << (dir / "table.csv").string() << ", "
            << (dir / "fit_grid.json").string() << ", " << (dir / "fit_exact.json").string() << '\n';
  return 0;
}

}  // namespace

CLI::App* add_rsm(CLI::App& app, RsmOptions& options) {
  CLI::App* cmd = app.add_subcommand("rsm", "Response surfaces: quadratic fits with ANOVA and term pooling");
  cmd->require_subcommand(1);
  options.fit = cmd->add_subcommand(
      "fit",
      "Fit a full quadratic and the pooled model to DATA.csv (columns z1..zk, then response); print JSON "
      "{\"full\": M, \"pooled\": M} with terms, coefficients, r2, adj_r2, pred_r2, anova rows (term, df, "
      "adj_ss, "
      "adj_ms, f, p); pooled also lists dropped");
  options.fit->add_option("data", options.data, "CSV file: z1..zk, then response")->required();
  options.quintic_jerk = cmd->add_subcommand(
      "quintic-jerk",
      "Run the paper's central composite experiment on the quintic peak jerk (20 runs, grid u step 0.01 and "
      "exact) and write DIR/table.csv, DIR/fit_grid.json, DIR/fit_exact.json");
  options.quintic_jerk->add_option("--out", options.out, "Output folder (created if missing)")->required();
  return cmd;
}

int run_rsm(const RsmOptions& options) {
  if (options.fit->parsed()) return run_fit(options.data);
  return run_quintic_jerk(options.out);
}

}  // namespace takt::cli
