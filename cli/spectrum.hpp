#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "takt/sim/spectrum.hpp"

namespace takt::cli {

struct SpectrumOptions {
  std::string spec;
  std::string signal = "velocity";
  std::string band;
  std::string out;
  double rate = kProfileSpectrumRate;
  double resolution = kProfileSpectrumResolution;
  bool hann = false;
};

/// `takt spectrum SPEC.toml [--signal velocity|acceleration] --band F1:F2 [--out DIR]`.
CLI::App* add_spectrum(CLI::App& app, SpectrumOptions& options);
int run_spectrum(const SpectrumOptions& options);

}  // namespace takt::cli
