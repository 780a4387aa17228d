#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace takt::cli {

struct SpectrumOptions {
  std::string spec;
  std::string signal = "velocity";
  std::string band;
  std::string out;
  double rate = 1000.0;
  double resolution = 0.01;
  bool hann = false;
};

/// `takt spectrum SPEC.toml [--signal velocity|acceleration] --band F1:F2 [--out DIR]`.
CLI::App* add_spectrum(CLI::App& app, SpectrumOptions& options);
int run_spectrum(const SpectrumOptions& options);

}  // namespace takt::cli
