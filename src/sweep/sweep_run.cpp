#include "takt/sweep/sweep_run.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/sweep/case_file.hpp"

namespace takt {
namespace {

constexpr std::string_view kCaseFile = "case.toml";

// A relative file name given from one folder, as the same file named from another.
std::string relocated(const std::string& name, const std::filesystem::path& from,
                      const std::filesystem::path& to) {
  const std::filesystem::path file(name);
  if (file.is_absolute()) return name;
  return (std::filesystem::absolute(from) / file).lexically_normal().lexically_relative(to).generic_string();
}

// The case's file: the base's text with the case's values, and every file the base names (given
// relative to the base, or for a varied one relative to the sweep file) named from the case's folder.
std::string case_file_text(const SweepSpec& spec, const SweepCase& c, const std::filesystem::path& folder) {
  std::vector<BaseKey> keys;
  std::vector<SweepValue> values = c.values;
  for (std::size_t a = 0; a < spec.vary.size(); ++a) {
    keys.push_back(spec.vary[a].key);
    if (spec.vary[a].key.type == KeyType::kPath)
      values[a] = relocated(std::get<std::string>(values[a]), spec.folder, folder);
  }
  const std::filesystem::path base_folder = (spec.folder / spec.base).parent_path();
  for (const auto& [key, name] : spec.file_keys) {
    keys.push_back(key);
    values.emplace_back(relocated(name, base_folder, folder));
  }
  return case_text(spec.base_text, keys, values);
}

void write_if_changed(const std::filesystem::path& file, const std::string& text) {
  if (std::filesystem::is_regular_file(file)) {
    try {
      if (read_text_file(file) == text) return;  // a resumed sweep leaves a complete case's file as it is
    } catch (const InputError&) {
    }
  }
  write_file_atomically(file, text, "--out");
}

}  // namespace

SweepPlan plan_sweep(const SweepSpec& spec, const std::filesystem::path& dir,
                     const std::filesystem::path& executable) {
  SweepPlan plan;
  plan.cases = sweep_cases(spec);
  const std::filesystem::path cases = std::filesystem::absolute(dir) / "cases";
  const std::filesystem::path working = std::filesystem::absolute(spec.folder.empty() ? "." : spec.folder);
  for (const SweepCase& c : plan.cases) {
    const std::filesystem::path folder = cases / case_name(c.index);
    plan.runs.push_back(
        {spec.command, folder / kCaseFile, folder, spec.args, working, spec.timeout, executable});
  }
  plan.outcomes.resize(plan.cases.size());
  return plan;
}

SweepPlan prepare_sweep(const SweepSpec& spec, const std::filesystem::path& dir,
                        const std::filesystem::path& executable) {
  SweepPlan plan = plan_sweep(spec, dir, executable);
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const CaseRun& run = plan.runs[i];
    create_output_folder(run.folder, "--out");
    write_if_changed(run.file, case_file_text(spec, plan.cases[i], run.folder));
    plan.outcomes[i] = completed_case(run);
  }
  return plan;
}

std::vector<CaseResult> gather_results(const SweepSpec& spec, const SweepPlan& plan) {
  std::vector<CaseResult> results;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const std::optional<CaseOutcome> outcome =
        plan.outcomes[i] ? plan.outcomes[i] : completed_case(plan.runs[i]);
    if (!outcome)
      throw InputError(plan.runs[i].folder.string() + ": the case has not run to its end (no done.json)");
    CaseResult r{plan.cases[i], *outcome, nullptr};
    if (outcome->ok) r.figures = case_figures(spec, plan.runs[i].folder);
    results.push_back(std::move(r));
  }
  return results;
}

std::vector<CaseResult> run_sweep(const SweepSpec& spec, const std::filesystem::path& dir,
                                  const std::filesystem::path& executable, int workers, bool with_figures,
                                  const std::function<void(const SweepProgress&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  SweepPlan plan = prepare_sweep(spec, dir, executable);
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (!plan.outcomes[i]) pending.push_back(i);
  }
  SweepProgress state{plan.runs.size(), plan.runs.size() - pending.size(), 0,
                      plan.runs.size() - pending.size(), 0.0};
  std::mutex report;
  std::atomic<std::size_t> next = 0;
  std::exception_ptr failure;
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (progress) progress(state);
  auto work = [&] {
    for (std::size_t k = next++; k < pending.size(); k = next++) {
      try {
        const CaseOutcome outcome = run_case(plan.runs[pending[k]]);
        const std::lock_guard lock(report);
        plan.outcomes[pending[k]] = outcome;
        ++state.finished;
        state.failed += outcome.ok ? 0 : 1;
        state.elapsed = elapsed();
        if (progress) progress(state);
      } catch (...) {
        const std::lock_guard lock(report);
        if (!failure) failure = std::current_exception();
        next = pending.size();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < std::max(1, workers); ++w) pool.emplace_back(work);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  const std::vector<CaseResult> results = gather_results(spec, plan);
  write_sweep_results(spec, results, elapsed(), dir, with_figures);
  return results;
}

}  // namespace takt
