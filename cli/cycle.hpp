#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "takt/cell/cycle.hpp"
#include "transfer.hpp"

namespace takt::cli {

struct CycleOptions {
  std::string cell;
  std::vector<std::string> route;
  std::string sequence = "backward";
  std::string out;
  CellSearchOptions search;
};

/// The cell, --route, --sequence and --out of `takt cycle` and `takt lot`.
void add_route_options(CLI::App& cmd, CycleOptions& options);
/// DIR/gantt.csv and DIR/gantt.svg.
void write_gantt(const std::vector<GanttActivity>& gantt, double span, const std::string& title,
                 const std::filesystem::path& dir);
/// "foup → aligner → foup".
std::string join_route(const std::vector<std::string>& route);

/// `takt cycle CELL.toml --route A,B,C,A [--sequence S] --out DIR`: the robot's steady cycle, its
/// schedule and wafers per hour.
CLI::App* add_cycle(CLI::App& app, CycleOptions& options);
int run_cycle(const CycleOptions& options);

}  // namespace takt::cli
