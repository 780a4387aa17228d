#include "takt/design/population_search.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <thread>

namespace takt {
namespace {

// SaDE's variant (rand/1/exp) and its self-adaptation (jDE); it stops early once the population's
// objectives and variables agree to these.
constexpr unsigned kDeVariant = 2;
constexpr unsigned kDeAdaptation = 1;
constexpr double kDeTolerance = 1e-9;

struct Udp {
  const SearchProblem* problem = nullptr;
  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return {problem->objective(x)};
  }
  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {problem->lower, problem->upper};
  }
};

SearchResult evolve_one(const SearchProblem& problem, const OptimizerOptions& o, unsigned seed,
                        const std::vector<std::vector<double>>& seeds) {
  pagmo::problem prob{Udp{&problem}};
  const auto random_members = std::size_t(std::max<long long>(0, o.population - (long long)seeds.size()));
  pagmo::population pop(prob, random_members, seed);
  for (const auto& x : seeds) pop.push_back(x);
  const pagmo::sade algo(unsigned(o.generations), kDeVariant, kDeAdaptation, kDeTolerance, kDeTolerance,
                         false, seed);
  pop = algo.evolve(pop);
  return {pop.champion_x(), pop.champion_f()[0], (long long)pop.get_problem().get_fevals()};
}

// Compass search: first steps this share of each variable's range, halved down to the last.
constexpr double kPolishFirstStep = 0.05;
constexpr double kPolishLastStep = 1e-7;
constexpr double kPolishReduction = 0.5;

}  // namespace

SearchResult polished(const SearchProblem& problem, const SearchResult& start, unsigned evaluations) {
  pagmo::problem prob{Udp{&problem}};
  pagmo::population pop(prob, 0u, 0u);
  pop.push_back(start.x, {start.value});
  const pagmo::compass_search algo(evaluations, kPolishFirstStep, kPolishLastStep, kPolishReduction);
  pop = algo.evolve(pop);
  SearchResult out = start;
  if (pop.champion_f()[0] < start.value) {
    out.x = pop.champion_x();
    out.value = pop.champion_f()[0];
  }
  out.evaluations = start.evaluations + (long long)pop.get_problem().get_fevals();
  return out;
}

namespace {

// Runs task(i) for i = 0 … count − 1 over `threads` threads; rethrows the first error by index.
template <class Task>
void for_each_index(int count, int threads, const Task& task) {
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(std::size_t(std::max(count, 0)));
  const auto work = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        task(std::size_t(i));
      } catch (...) {
        errors[std::size_t(i)] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, count); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace

std::vector<SearchResult> polished_each(const SearchProblem& problem,
                                        const std::vector<std::vector<double>>& starts, unsigned evaluations,
                                        int threads) {
  std::vector<SearchResult> out(starts.size());
  for_each_index(int(starts.size()), threads, [&](std::size_t i) {
    out[i] = polished(problem, {starts[i], problem.objective(starts[i]), 1}, evaluations);
  });
  return out;
}

std::vector<SearchResult> population_bests(const SearchProblem& problem, const OptimizerOptions& o,
                                           const std::vector<std::vector<double>>& seeds,
                                           unsigned polish_evaluations, const SearchProblem* polish_problem) {
  const SearchProblem& polish = polish_problem ? *polish_problem : problem;
  std::vector<SearchResult> found(kSearchPopulations);
  for_each_index(kSearchPopulations, o.threads, [&](std::size_t i) {
    found[i] = evolve_one(problem, o, o.seed + unsigned(i), seeds);
    if (polish_evaluations > 0) found[i] = polished(polish, found[i], polish_evaluations);
  });
  return found;
}

SearchResult population_search(const SearchProblem& problem, const OptimizerOptions& o,
                               const std::vector<std::vector<double>>& seeds, unsigned polish_evaluations,
                               const SearchProblem* polish_problem) {
  const std::vector<SearchResult> found =
      population_bests(problem, o, seeds, polish_evaluations, polish_problem);
  SearchResult best = found.front();
  long long evaluations = 0;
  for (const SearchResult& f : found) {
    evaluations += f.evaluations;
    if (f.value < best.value) best = f;
  }
  best.evaluations = evaluations;
  return best;
}

}  // namespace takt
