#include "solve.hpp"

#include <algorithm>
#include <iostream>
#include <thread>

#include "takt/io/atomic_file.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/spec/solve_file.hpp"

namespace takt::cli {
namespace {

// Cases solved and written at a time, so that a large batch needs memory for one block only.
constexpr std::size_t kBlockCases = 1 << 16;
// A result row's usual length: reserved up front, so that a block's text is not copied as it grows.
constexpr std::size_t kRowBytes = 512;
// Files at least this large (about 10⁵ cases) report their progress on stderr, once a block.
constexpr std::size_t kProgressBytes = std::size_t(1) << 23;

}  // namespace

CLI::App* add_solve(CLI::App& app, SolveOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "solve",
      "Time-optimal motions from any state to any state, one case a row (docs/profile-spec.md, "
      "\"takt solve\"): writes RESULTS.csv with each case's duration, brake duration, status, message and "
      "phases");
  cmd->add_option("cases", options.cases, "Cases (CSV: p0,v0,a0,pf,vf,af,v_max,v_min,a_max,a_min,j_max)")
      ->required();
  cmd->add_option("--out", options.out, "Results file (CSV)")->required();
  cmd->add_option("--threads", options.threads, "Threads (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  return cmd;
}

int run_solve(const SolveOptions& options) {
  const std::string text = read_text_file(options.cases);
  SolveCasesReader reader(text, options.cases);
  const int threads =
      options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  AtomicFile out(options.out, "--out");
  out.write(solve_results_header(reader.header()));
  std::size_t total = 0, failed = 0;
  std::vector<SolveRow> rows(kBlockCases);
  std::vector<SolveCase> cases;
  for (bool more = true; more;) {
    std::size_t count = 0;
    while (count < kBlockCases && (more = reader.next(rows[count]))) ++count;
    cases.clear();
    for (std::size_t i = 0; i < count; ++i) cases.push_back(rows[i].input);
    std::vector<SolveOutcome> outcomes = solve_time_optimal(cases, threads);
    std::string block;
    block.reserve(count * kRowBytes);
    for (std::size_t i = 0; i < count; ++i) {
      if (!rows[i].error.empty()) outcomes[i] = {JerkTrajectory{}, rows[i].error};
      failed += outcomes[i].ok() ? 0 : 1;
      append_solve_result(block, rows[i].text, outcomes[i]);
    }
    out.write(block);
    total += count;
    if (count > 0 && text.size() >= kProgressBytes) std::cerr << "solve: " << total << " cases\n";
  }
  out.commit();
  std::cout << "solve: " << total << " cases, " << total - failed << " ok, " << failed << " error -> "
            << options.out << "\n";
  return 0;
}

}  // namespace takt::cli
