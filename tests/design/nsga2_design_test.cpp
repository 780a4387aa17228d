#include "takt/design/nsga2_design.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "takt/design/quintic_jerk_experiment.hpp"
#include "takt/error.hpp"
#include "takt/metrics/profile_metrics.hpp"

namespace takt {
namespace {

const DesignLimits kLinear{680.0, 800.0, 0.42, 1709.14, 1709.14};
constexpr double kRoundoff = 1e-12;

TEST(Nsga2Design, EveryFrontPointIsFeasibleAndReproducesItsObjectives) {
  const BezierDesignProblem problem(kLinear, default_ramp_bounds(5), default_ramp_bounds(3));
  const DesignResult r =
      design_nsga2(problem, {.population = 40, .generations = 40, .seed = 3, .threads = 2});
  ASSERT_FALSE(r.front.empty());
  const auto [lo, hi] = problem.bounds();
  for (const DesignPoint& p : r.front) {
    for (size_t i = 0; i < p.x.size(); ++i) {
      ASSERT_GE(p.x[i], lo[i]);
      ASSERT_LE(p.x[i], hi[i]);
    }
    // Rebuilt as a profile and measured independently of the optimizer's bookkeeping.
    const ProfileMetrics m = compute_metrics(Profile(problem.profile(p.x)));
    EXPECT_NEAR(m.travel_time, p.objectives[0], kRoundoff * m.travel_time);
    EXPECT_NEAR(m.peak_jerk, p.objectives[1], kRoundoff * m.peak_jerk);
    EXPECT_LE(m.peak_acceleration, kLinear.acceleration * (1 + kRoundoff));
    EXPECT_LE(m.peak_deceleration, kLinear.deceleration * (1 + kRoundoff));
    EXPECT_GE(m.cruise_time, 0.0);
  }
  for (size_t i = 1; i < r.front.size(); ++i) {
    EXPECT_LT(r.front[i - 1].objectives[0], r.front[i].objectives[0]);
    EXPECT_GT(r.front[i - 1].objectives[1], r.front[i].objectives[1]);  // strict front
  }
}

TEST(Nsga2Design, SameSeedSameFrontWhateverTheThreadCount) {
  const BezierDesignProblem problem(kLinear, default_ramp_bounds(3), std::nullopt);
  const DesignResult one =
      design_nsga2(problem, {.population = 40, .generations = 30, .seed = 9, .threads = 1});
  const DesignResult two =
      design_nsga2(problem, {.population = 40, .generations = 30, .seed = 9, .threads = 2});
  ASSERT_EQ(one.front.size(), two.front.size());
  for (size_t i = 0; i < one.front.size(); ++i) {
    EXPECT_EQ(one.front[i].x, two.front[i].x);
    EXPECT_EQ(one.front[i].objectives, two.front[i].objectives);
  }
  EXPECT_EQ(one.hypervolume, two.hypervolume);
}

// The symmetric cubic front computed independently: a dense grid over (x1, x2) with, for each, the
// shape c that minimises Eq 4's peak jerk under the closed-form slip constraint x2/(x1(1 − c)) ≤ a.
std::vector<Objectives> cubic_grid_front(const DesignLimits& l) {
  constexpr int kGrid = 300;
  constexpr int kShapes = 400;
  std::vector<Objectives> points;
  const double tc = l.motor_time_constant;
  for (int i = 0; i <= kGrid; ++i) {
    const double x1 = tc + 1.5 * tc * i / kGrid;
    for (int k = 0; k <= kGrid; ++k) {
      const double x2 = l.distance / (5 * tc) + (l.velocity - l.distance / (5 * tc)) * k / kGrid;
      if (x1 * x2 > l.distance) continue;
      const double c_max = std::min(0.99, 1.0 - x2 / (x1 * l.acceleration));
      if (c_max < 0.375) continue;
      double best = INFINITY;
      for (int s = 0; s <= kShapes; ++s) {
        const double c = 0.375 + (c_max - 0.375) * s / kShapes;
        const double j =
            50 * std::sqrt(5.0) * x2 * c / (81 * x1 * x1 * std::pow(1 - c, 2.5) * std::sqrt(3 * c - 1));
        best = std::min(best, j);
      }
      points.push_back({x1 + l.distance / x2, best});
    }
  }
  std::vector<Objectives> front;
  for (const size_t i : strict_pareto_front(points)) front.push_back(points[i]);
  return front;
}

TEST(Nsga2Design, CubicFrontReachesTheGridFrontsHypervolume) {
  const BezierDesignProblem problem(kLinear, default_ramp_bounds(3), std::nullopt);
  const DesignResult r =
      design_nsga2(problem, {.population = 100, .generations = 250, .seed = 1, .threads = 2});
  const std::vector<Objectives> grid = cubic_grid_front(kLinear);
  Objectives reference{0.0, 0.0};
  for (const auto* set : {&grid}) {
    for (const auto& p : *set) reference = {std::max(reference[0], p[0]), std::max(reference[1], p[1])};
  }
  for (const auto& p : r.front) {
    reference = {std::max(reference[0], p.objectives[0]), std::max(reference[1], p.objectives[1])};
  }
  reference = {1.1 * reference[0], 1.1 * reference[1]};
  std::vector<Objectives> found;
  for (const auto& p : r.front) found.push_back(p.objectives);
  const double hv_nsga = hypervolume(found, reference);
  const double hv_grid = hypervolume(grid, reference);
  EXPECT_GE(hv_nsga, 0.995 * hv_grid) << "NSGA-II " << hv_nsga << " vs grid " << hv_grid;
  RecordProperty("hypervolume_ratio", std::to_string(hv_nsga / hv_grid));
}

TEST(Nsga2Design, RotaryDesignsKeepTheCentripetalPartWithinTheLimit) {
  // The paper's rotation: 90°, v_max = π/3 rad/s, tc = 0.42 s, 2.591 rad/s² (per unit radius).
  DesignLimits l{M_PI / 2, M_PI / 3, 0.42, 2.591, 2.591};
  l.rotary = true;
  const BezierDesignProblem problem(l, default_ramp_bounds(3), std::nullopt);
  const DesignResult r =
      design_nsga2(problem, {.population = 40, .generations = 40, .seed = 5, .threads = 2});
  for (const DesignPoint& p : r.front) {
    const Profile profile(problem.profile(p.x));
    for (int k = 0; k <= 2000; ++k) {
      const State s = profile.at(profile.duration() * k / 2000.0);
      const double wafer = std::sqrt(s.acceleration * s.acceleration + std::pow(s.velocity, 4));
      ASSERT_LE(wafer, l.acceleration * (1 + 1e-9)) << "t = " << profile.duration() * k / 2000.0;
    }
  }
}

TEST(BezierDesign, ResponseSurfaceObjectiveIsThePapersEquation10) {
  std::vector<std::vector<double>> z;
  std::vector<double> jerk;
  for (const auto& run : quintic_jerk_experiment()) {
    z.push_back(run.coded);
    jerk.push_back(run.grid_peak_jerk);
  }
  BezierDesignProblem problem({680.0, 800.0, 0.42, 1e6, 1e6}, default_ramp_bounds(5), std::nullopt);
  problem.use_jerk_surface(
      {pool_response_surface(z, jerk), {kPaperQuinticFactors.begin(), kPaperQuinticFactors.end()}, 650.0});
  // At x2/x1² = 650 and the box centre (z = 0) the objective is Eq 10's constant, 3615; at twice
  // x2/x1² it doubles; at z = (1, 0, 0) it is 3615 + 3064 + 2453.
  EXPECT_NEAR(problem.evaluate({1.0, 650.0, 0.30, 0.45, 0.30}).peak_jerk, 3615.0, 0.5);
  EXPECT_NEAR(problem.evaluate({1.0, 1300.0, 0.30, 0.45, 0.30}).peak_jerk, 2 * 3615.0, 1.0);
  EXPECT_NEAR(problem.evaluate({1.0, 650.0, 0.40, 0.45, 0.30}).peak_jerk, 3615.0 + 3064.0 + 2453.0, 1.5);
  EXPECT_THROW(
      BezierDesignProblem({680.0, 800.0, 0.42, 1e6, 1e6}, default_ramp_bounds(5), default_ramp_bounds(3))
          .use_jerk_surface({}),
      InputError);
}

TEST(Nsga2Design, RejectsBadOptionsAndInfeasibleLimits) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  const BezierDesignProblem problem(kLinear, default_ramp_bounds(3), std::nullopt);
  EXPECT_THAT([&] { (void)design_nsga2(problem, {.population = 10}); },
              ThrowsMessage<InputError>(HasSubstr("optimizer.population")));
  EXPECT_THAT(
      [] {
        (void)BezierDesignProblem({680.0, 100.0, 0.42, 1709.0, 1709.0}, default_ramp_bounds(3), std::nullopt);
      },
      ThrowsMessage<InputError>(HasSubstr("infeasible limits")));
  EXPECT_THAT(
      [] {
        (void)BezierDesignProblem(kLinear, {3, {0.6}, {0.5}}, std::nullopt);
      },
      ThrowsMessage<InputError>(HasSubstr("bounds are empty")));
  // A slip limit so low that no ramp within the bounds can respect it.
  const BezierDesignProblem hopeless({680.0, 800.0, 0.42, 1.0, 1.0}, default_ramp_bounds(3), std::nullopt);
  EXPECT_THAT([&] { (void)design_nsga2(hopeless, {.population = 8, .generations = 2}); },
              ThrowsMessage<InputError>(HasSubstr("no feasible design")));
}

}  // namespace
}  // namespace takt
