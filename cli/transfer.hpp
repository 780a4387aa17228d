#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "takt/design/nsga2_design.hpp"
#include "takt/error.hpp"

namespace takt::cli {

/// The search options a cell command shares: seed, threads, population, generations.
struct CellSearchOptions {
  OptimizerOptions optimizer;
  /// Adds --seed, --threads, --population, --generations to a command.
  void add_to(CLI::App& cmd);
};

/// f()'s result; an InputError it throws names the cell file first, unless it names an option (its
/// message starts with "--").
template <class F>
auto naming_cell_file(const std::string& cell, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.starts_with("--")) throw;
    throw InputError(cell + ": " + what);
  }
}

struct TransferOptions {
  std::string cell;
  std::string from;
  std::string to;
  std::string out;
  CellSearchOptions search;
};

/// `takt transfer CELL.toml --from A --to B --out DIR`: the fastest slip-safe, keep-out-safe transfer.
CLI::App* add_transfer(CLI::App& app, TransferOptions& options);
int run_transfer(const TransferOptions& options);

}  // namespace takt::cli
