// The takt command: wires each subcommand's options to a library call.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "design.hpp"
#include "evaluate.hpp"
#include "ilc.hpp"
#include "modal.hpp"
#include "rsm.hpp"
#include "sample.hpp"
#include "simulate.hpp"
#include "spectrum.hpp"
#include "takt/error.hpp"

namespace {

constexpr int kInputErrorStatus = 2;
constexpr int kInternalErrorStatus = 1;

int fail(const std::string& message, int status = kInputErrorStatus) {
  std::cerr << "error: " << message << '\n';
  return status;
}

int run(int argc, char** argv) {
  CLI::App app{"takt: design, check and tune point-to-point motion profiles for wafer-transfer robots"};
  app.require_subcommand(1);
  takt::cli::EvaluateOptions evaluate;
  takt::cli::SampleOptions sample;
  CLI::App* evaluate_cmd = takt::cli::add_evaluate(app, evaluate);
  CLI::App* sample_cmd = takt::cli::add_sample(app, sample);
  takt::cli::DesignOptions design;
  CLI::App* design_cmd = takt::cli::add_design(app, design);
  takt::cli::SimulateOptions simulate;
  CLI::App* simulate_cmd = takt::cli::add_simulate(app, simulate);
  takt::cli::SpectrumOptions spectrum;
  CLI::App* spectrum_cmd = takt::cli::add_spectrum(app, spectrum);
  takt::cli::ModalOptions modal;
  CLI::App* modal_cmd = takt::cli::add_modal(app, modal);
  takt::cli::IlcOptions ilc;
  CLI::App* ilc_cmd = takt::cli::add_ilc(app, ilc);
  takt::cli::IlcStepOptions ilc_step;
  CLI::App* ilc_step_cmd = takt::cli::add_ilc_step(app, ilc_step);
  takt::cli::RsmOptions rsm;
  CLI::App* rsm_cmd = takt::cli::add_rsm(app, rsm);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    if (what.find('\n') != std::string::npos) what = what.substr(0, what.find('\n'));
    return fail(what + " (see takt --help)");
  }
  try {
    if (evaluate_cmd->parsed()) return takt::cli::run_evaluate(evaluate);
    if (sample_cmd->parsed()) return takt::cli::run_sample(sample);
    if (rsm_cmd->parsed()) return takt::cli::run_rsm(rsm);
    if (design_cmd->parsed()) return takt::cli::run_design(design);
    if (simulate_cmd->parsed()) return takt::cli::run_simulate(simulate);
    if (spectrum_cmd->parsed()) return takt::cli::run_spectrum(spectrum);
    if (modal_cmd->parsed()) return takt::cli::run_modal(modal);
    if (ilc_cmd->parsed()) return takt::cli::run_ilc_command(ilc);
    if (ilc_step_cmd->parsed()) return takt::cli::run_ilc_step(ilc_step);
  } catch (const takt::InputError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    return fail(std::string("internal: ") + e.what(), kInternalErrorStatus);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    return fail(std::string("internal: ") + e.what(), kInternalErrorStatus);
  } catch (...) {
    return fail("internal: unknown exception", kInternalErrorStatus);
  }
}
