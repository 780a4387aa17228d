#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "takt/ilc/learning_control.hpp"

namespace takt::cli {

struct IlcOptions {
  std::string spec;
  std::string robot;
  std::string out;
  int iterations = IlcSettings{}.iterations;
  double gain = IlcSettings{}.gain;
  double cutoff = IlcSettings{}.cutoff;
};

struct IlcStepOptions {
  std::string reference;
  std::string input;
  std::string measured;
  std::string out;
  double gain = IlcSettings{}.gain;
  double cutoff = IlcSettings{}.cutoff;
};

/// `takt ilc SPEC.toml --robot ROBOT.toml --iterations N [--gain A] [--cutoff HZ] --out DIR`.
CLI::App* add_ilc(CLI::App& app, IlcOptions& options);
int run_ilc_command(const IlcOptions& options);

/// `takt ilc-step --reference REF.csv --input IN.csv --measured ENC.csv --out NEXT.csv`.
CLI::App* add_ilc_step(CLI::App& app, IlcStepOptions& options);
int run_ilc_step(const IlcStepOptions& options);

}  // namespace takt::cli
