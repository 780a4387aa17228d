#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace takt::cli {

struct ExportOptions {
  std::string spec;
  std::string format;
  std::string out;
  double tolerance = 0.0;
  std::optional<double> period;
  std::string counts_per_unit;
  std::string axes;
  std::string unit;
};

/// `takt export SPEC --format pvt|pvat|galil|pmac --out FILE`: a knot table or controller program with
/// a certified interpolation error, and its sidecar FILE.json (docs/export.md).
CLI::App* add_export(CLI::App& app, ExportOptions& options);
int run_export(const ExportOptions& options);

}  // namespace takt::cli
