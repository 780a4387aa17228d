// The takt command: wires each subcommand's options to a library call.
#include <CLI/CLI.hpp>
#include <exception>
#include <functional>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include "calibrate.hpp"
#include "check.hpp"
#include "cycle.hpp"
#include "design.hpp"
#include "evaluate.hpp"
#include "export.hpp"
#include "help_formatter.hpp"
#include "ilc.hpp"
#include "lot.hpp"
#include "modal.hpp"
#include "rsm.hpp"
#include "sample.hpp"
#include "simulate.hpp"
#include "solve.hpp"
#include "spectrum.hpp"
#include "stop.hpp"
#include "study.hpp"
#include "swap.hpp"
#include "sweep.hpp"
#include "takt/error.hpp"
#include "takt/version.hpp"
#include "transfer.hpp"

namespace {

constexpr int kInputErrorStatus = 2;
constexpr int kInternalErrorStatus = 1;

int fail(const std::string& message, int status = kInputErrorStatus) {
  std::cerr << "error: " << message << '\n';
  return status;
}

int run(int argc, char** argv) {
  CLI::App app{"takt: design, check and tune point-to-point motion profiles for wafer-transfer robots"};
  app.set_version_flag("--version", "takt " + std::string(takt::version()), "Print takt's version and exit");
  app.require_subcommand(1);
  app.formatter(std::make_shared<takt::cli::HelpFormatter>());
  // Each subcommand: its options, where CLI11 fills them, and the call that runs it.
  takt::cli::EvaluateOptions evaluate;
  takt::cli::SampleOptions sample;
  takt::cli::CheckOptions check;
  takt::cli::ExportOptions export_options;
  takt::cli::DesignOptions design;
  takt::cli::SimulateOptions simulate;
  takt::cli::SpectrumOptions spectrum;
  takt::cli::ModalOptions modal;
  takt::cli::IlcOptions ilc;
  takt::cli::IlcStepOptions ilc_step;
  takt::cli::RsmOptions rsm;
  takt::cli::StudyOptions study;
  takt::cli::TransferOptions transfer;
  takt::cli::CycleOptions cycle;
  takt::cli::LotOptions lot;
  takt::cli::SwapOptions swap;
  takt::cli::CalibrateOptions calibrate;
  takt::cli::SolveOptions solve;
  takt::cli::StopOptions stop;
  takt::cli::SweepOptions sweep;
  const std::vector<std::pair<CLI::App*, std::function<int()>>> commands = {
      {takt::cli::add_evaluate(app, evaluate), [&] { return takt::cli::run_evaluate(evaluate); }},
      {takt::cli::add_sample(app, sample), [&] { return takt::cli::run_sample(sample); }},
      {takt::cli::add_check(app, check), [&] { return takt::cli::run_check(check); }},
      {takt::cli::add_export(app, export_options), [&] { return takt::cli::run_export(export_options); }},
      {takt::cli::add_design(app, design), [&] { return takt::cli::run_design(design); }},
      {takt::cli::add_simulate(app, simulate), [&] { return takt::cli::run_simulate(simulate); }},
      {takt::cli::add_spectrum(app, spectrum), [&] { return takt::cli::run_spectrum(spectrum); }},
      {takt::cli::add_modal(app, modal), [&] { return takt::cli::run_modal(modal); }},
      {takt::cli::add_ilc(app, ilc), [&] { return takt::cli::run_ilc_command(ilc); }},
      {takt::cli::add_ilc_step(app, ilc_step), [&] { return takt::cli::run_ilc_step(ilc_step); }},
      {takt::cli::add_rsm(app, rsm), [&] { return takt::cli::run_rsm(rsm); }},
      {takt::cli::add_study(app, study), [&] { return takt::cli::run_study_command(study); }},
      {takt::cli::add_transfer(app, transfer), [&] { return takt::cli::run_transfer(transfer); }},
      {takt::cli::add_cycle(app, cycle), [&] { return takt::cli::run_cycle(cycle); }},
      {takt::cli::add_lot(app, lot), [&] { return takt::cli::run_lot(lot); }},
      {takt::cli::add_swap(app, swap), [&] { return takt::cli::run_swap(swap); }},
      {takt::cli::add_calibrate(app, calibrate), [&] { return takt::cli::run_calibrate(calibrate); }},
      {takt::cli::add_solve(app, solve), [&] { return takt::cli::run_solve(solve); }},
      {takt::cli::add_stop(app, stop), [&] { return takt::cli::run_stop(stop); }},
      {takt::cli::add_sweep(app, sweep), [&] { return takt::cli::run_sweep_command(sweep); }},
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    if (what.find('\n') != std::string::npos) what = what.substr(0, what.find('\n'));
    return fail(what + " (see takt --help)");
  }
  try {
    for (const auto& [command, run_command] : commands) {
      if (command->parsed()) return run_command();
    }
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
