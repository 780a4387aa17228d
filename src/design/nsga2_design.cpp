#include "takt/design/nsga2_design.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <string>
#include <thread>

#include "takt/error.hpp"

namespace takt {
namespace {

// Far above any feasible objective (seconds, unit/s³) yet leaving v resolvable to ~1e-12.
constexpr double kPenalty = 1e30;

Objectives score(const DesignEvaluation& e) {
  if (e.feasible()) return e.objectives;
  const double p = kPenalty * (1.0 + e.violation);
  return {p, p};
}

// The pagmo user-defined problem: two objectives, box bounds, no pagmo-visible constraints.
struct DesignUdp {
  const DesignProblem* problem = nullptr;
  std::atomic<long long>* evaluations = nullptr;

  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    evaluations->fetch_add(1, std::memory_order_relaxed);
    const Objectives f = score(problem->evaluate(x));
    return {f[0], f[1]};
  }
  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return problem->bounds();
  }
  [[nodiscard]] pagmo::vector_double::size_type get_nobj() const { return 2; }
  [[nodiscard]] pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
};

// Worker threads kept for the whole run (starting threads every generation cost more than the
// work on two cores). run(n, work) calls work(begin, end) on n items split in fixed slices, one per
// thread, the calling thread taking the first: which thread computes a slice never changes a result.
class WorkerPool {
 public:
  explicit WorkerPool(int threads) : slices_(std::max(1, threads)) {
    for (int k = 1; k < slices_; ++k) workers_.emplace_back([this, k] { serve(k); });
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }

  void run(std::size_t n, const std::function<void(std::size_t, std::size_t)>& work) {
    {
      const std::lock_guard lock(mutex_);
      work_ = &work;
      n_ = n;
      pending_ = slices_ - 1;
      ++generation_;
    }
    wake_.notify_all();
    work(0, n / std::size_t(slices_));
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
  }

 private:
  void serve(int k) {
    unsigned long long seen = 0;
    for (;;) {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      const auto* work = work_;
      const std::size_t n = n_;
      lock.unlock();
      const auto t = std::size_t(slices_);
      (*work)(n * std::size_t(k) / t, n * std::size_t(k + 1) / t);
      lock.lock();
      if (--pending_ == 0) done_.notify_one();
    }
  }

  int slices_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t, std::size_t)>* work_ = nullptr;
  std::size_t n_ = 0;
  int pending_ = 0;
  unsigned long long generation_ = 0;
  bool stop_ = false;
};

// The batch fitness evaluator pagmo calls; copies share one pool.
struct ThreadedBfe {
  std::shared_ptr<WorkerPool> pool;

  [[nodiscard]] pagmo::vector_double operator()(const pagmo::problem& p,
                                                const pagmo::vector_double& dvs) const {
    const auto dim = p.get_nx();
    const auto n = dvs.size() / dim;
    const auto* udp = p.extract<DesignUdp>();
    pagmo::vector_double out(n * 2);
    const std::function<void(std::size_t, std::size_t)> work = [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const pagmo::vector_double x(dvs.begin() + std::ptrdiff_t(i * dim),
                                     dvs.begin() + std::ptrdiff_t((i + 1) * dim));
        const auto f = udp->fitness(x);
        out[2 * i] = f[0];
        out[2 * i + 1] = f[1];
      }
    };
    pool->run(n, work);
    return out;
  }
};

}  // namespace

void OptimizerOptions::validate() const {
  if (population < 8 || population % 4 != 0) {
    throw InputError("optimizer.population must be a multiple of 4 and at least 8 for NSGA-II (got " +
                     std::to_string(population) + ")");
  }
  if (generations < 1)
    throw InputError("optimizer.generations must be >= 1 (got " + std::to_string(generations) + ")");
  if (threads < 1 || threads > OptimizerOptions::kMaxThreads) {
    throw InputError("optimizer.threads must be from 1 to 256 (got " + std::to_string(threads) + ")");
  }
}

DesignResult front_result(const DesignProblem& problem, std::vector<DesignPoint> points) {
  DesignResult result;
  std::vector<DesignPoint> feasible;
  for (DesignPoint& p : points) {
    // Re-evaluated from its own variables: what the front reports is what the design is.
    const DesignEvaluation e = problem.evaluate(p.x);
    if (!e.feasible()) continue;
    p.objectives = e.objectives;
    feasible.push_back(std::move(p));
  }
  if (feasible.empty()) {
    throw InputError(
        "no feasible design found: the slip limits cannot be met within the ramp-time, velocity and "
        "ratio bounds (try looser limits or more generations)");
  }
  std::vector<Objectives> met, objectives;  // every feasible design's, the front's
  for (const auto& p : feasible) met.push_back(p.objectives);
  for (const std::size_t k : strict_pareto_front(met)) {
    objectives.push_back(met[k]);
    result.front.push_back(std::move(feasible[k]));
  }
  result.knee = knee_index(objectives);
  Objectives worst{0.0, 0.0};
  for (const auto& o : objectives) worst = {std::max(worst[0], o[0]), std::max(worst[1], o[1])};
  result.reference = {kHypervolumeReferenceScale * worst[0], kHypervolumeReferenceScale * worst[1]};
  result.hypervolume = hypervolume(objectives, result.reference);
  return result;
}

DesignResult design_nsga2(const DesignProblem& problem, const OptimizerOptions& options,
                          const DesignProgress& progress, const std::vector<std::vector<double>>& seeds) {
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  std::atomic<long long> evaluations{0};
  pagmo::problem prob{DesignUdp{&problem, &evaluations}};
  const pagmo::bfe bfe{ThreadedBfe{std::make_shared<WorkerPool>(options.threads)}};
  pagmo::population pop(prob, bfe, pagmo::population::size_type(options.population), options.seed);
  for (std::size_t i = 0; i < std::min(seeds.size(), pop.size()); ++i) pop.set_x(i, seeds[i]);
  // One generation per evolve call, so that progress can be reported; NSGA-II keeps no state
  // between calls but its random engine, which is reseeded deterministically each time.
  // Deb's usual settings: crossover 0.9 with distribution index 20, mutation 1/n with index 20.
  const double mutation = 1.0 / double(problem.dimension());
  pagmo::nsga2 algorithm(1u, 0.9, 20.0, mutation, 20.0, options.seed);
  algorithm.set_bfe(bfe);
  // Every feasible design the run meets is offered to an archive that keeps the strict front: the
  // final population alone holds only `population` points of a continuous front.
  std::vector<DesignPoint> archive;
  auto update_archive = [&](const pagmo::population& p) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto& f = p.get_f()[i];
      if (f[0] < kPenalty) archive.push_back({p.get_x()[i], {f[0], f[1]}});
    }
    std::vector<Objectives> points;
    for (const auto& a : archive) points.push_back(a.objectives);
    std::vector<DesignPoint> front;
    for (const std::size_t k : strict_pareto_front(points)) front.push_back(std::move(archive[k]));
    archive = std::move(front);
  };
  update_archive(pop);
  for (int g = 0; g < options.generations; ++g) {
    algorithm.set_seed(options.seed + unsigned(g) * 7919u);
    pop = algorithm.evolve(pop);
    update_archive(pop);
    if (progress) progress(g + 1, options.generations, archive.size());
  }

  DesignResult result = front_result(problem, std::move(archive));
  result.evaluations = evaluations.load();
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace takt
