#pragma once

// Cases and checks shared by the tests of motion from any state (docs/method.md, "Motion from any
// state"): the peer generator's random draw, and the phases integrated here with every rule checked,
// without the code under test's own formulas.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/tolerances.hpp"
#include "takt/profile/jerk_trajectory.hpp"
#include "takt/profile/state_limits.hpp"

namespace takt::test {

// The contract: the end within 1e-8, the limits within 1e-9, both relative.
constexpr double kEndClosure = 1e-8;
constexpr double kLimitClosure = 1e-9;
// A peer's duration is matched to this share, or beaten.
constexpr double kPeerAgreement = 1e-8;

inline double relative_gap(double x, double target) {
  return std::abs(x - target) / std::max(1.0, std::abs(target));
}

struct Case {
  State start, target;
  StateLimits limits;
};

// Drawn as the peer generator's own random suite draws them: positions N(0, 4); velocities and
// accelerations N(0, 0.8), each non-zero with probability 0.9 / 0.8 / 0.7 / 0.6; limits U(0.08, 16)
// beyond the target's magnitude, asymmetric. Targets the limits cannot have led to are drawn again.
class CaseDraw {
 public:
  explicit CaseDraw(unsigned seed) : random_(seed) {}
  Case next() {
    for (;;) {
      Case c;
      c.start = {position_(random_), maybe(0.9), maybe(0.8), 0.0};
      c.target = {position_(random_), maybe(0.7), maybe(0.6), 0.0};
      const double v = std::abs(c.target.velocity), a = std::abs(c.target.acceleration);
      c.limits = {limit_(random_) + v, -limit_(random_) - v, limit_(random_) + a, -limit_(random_) - a,
                  limit_(random_)};
      const double before = c.target.acceleration * c.target.acceleration / (2 * c.limits.j_max);
      const bool reachable = !(c.target.acceleration < 0 && c.target.velocity + before > c.limits.v_max) &&
                             !(c.target.acceleration > 0 && c.target.velocity - before < c.limits.v_min);
      if (reachable) return c;
    }
  }

 private:
  double maybe(double p) { return unit_(random_) < p ? dynamic_(random_) : 0.0; }
  std::mt19937_64 random_;
  std::normal_distribution<double> position_{0.0, 4.0}, dynamic_{0.0, 0.8};
  std::uniform_real_distribution<double> limit_{0.08, 16.0}, unit_{0.0, 1.0};
};

struct Integrated {
  State end;
  std::string broken;  // the first rule broken, or ""
};

// The phases integrated here, with each rule checked: past the brake the acceleration is inside its
// limits, and the velocity is inside its own or on its way back to them (a start that had to pass a
// limit returns monotonically); the position is the integral of the velocity (Simpson's rule is
// exact on a phase's quadratic velocity).
inline Integrated integrate(const JerkTrajectory& trajectory, const StateLimits& l) {
  const double v_slack = kLimitClosure * std::max(l.v_max, -l.v_min);
  const double a_slack = kLimitClosure * std::max(l.a_max, -l.a_min);
  State s = trajectory.start();
  double t = 0.0;
  const auto phases = trajectory.phases();
  for (size_t i = 0; i < phases.size(); ++i) {
    const double dt = phases[i].duration, j = phases[i].jerk;
    const State mid = trajectory.at(t + 0.5 * dt), after = trajectory.at(t + dt);
    const double integral = dt / 6.0 * (s.velocity + 4 * mid.velocity + after.velocity);
    if (std::abs(after.position - s.position - integral) >
        kRoundoff * std::max(1.0, std::abs(integral)) * 1e3)
      return {s, "position is not the integral of velocity in phase " + std::to_string(i)};
    const State next{s.position + dt * (s.velocity + dt * (s.acceleration / 2 + dt * j / 6)),
                     s.velocity + dt * (s.acceleration + dt * j / 2), s.acceleration + dt * j, 0.0};
    if (int(i) >= trajectory.brake_phases()) {
      if (next.acceleration > l.a_max + a_slack || next.acceleration < l.a_min - a_slack)
        return {s, "acceleration outside its limits after phase " + std::to_string(i)};
      // Velocity extremes in the phase: its ends and where the acceleration passes zero.
      std::vector<std::pair<double, double>> points{{next.velocity, next.acceleration}};
      if (j != 0.0 && s.acceleration * next.acceleration < 0.0)
        points.push_back({s.velocity - s.acceleration * s.acceleration / (2 * j), 0.0});
      for (const auto& [v, a] : points) {
        const bool above = v > l.v_max + v_slack, below = v < l.v_min - v_slack;
        if ((above && !(a < 0.0)) || (below && !(a > 0.0)))
          return {s, "velocity outside its limits and not returning, phase " + std::to_string(i)};
      }
    }
    s = next;
    t += dt;
  }
  return {s, ""};
}

inline void expect_reaches_within_limits(const Case& c, const JerkTrajectory& trajectory) {
  const Integrated run = integrate(trajectory, c.limits);
  ASSERT_EQ(run.broken, "");
  EXPECT_LE(relative_gap(run.end.position, c.target.position), kEndClosure);
  EXPECT_LE(relative_gap(run.end.velocity, c.target.velocity), kEndClosure);
  EXPECT_LE(relative_gap(run.end.acceleration, c.target.acceleration), kEndClosure);
  const State past = trajectory.at(trajectory.duration() + 1.0);  // holds the target's acceleration
  EXPECT_NEAR(past.acceleration, c.target.acceleration,
              kEndClosure * std::max(1.0, std::abs(c.target.acceleration)));
}

/// The rows of a stored peer table in tests/data/time_optimal/, its header line skipped.
inline std::vector<std::vector<double>> peer_rows(const std::string& name) {
  std::ifstream in(std::string(TAKT_EXAMPLES_DIR) + "/../tests/data/time_optimal/" + name);
  std::vector<std::vector<double>> rows;
  std::string line;
  if (!std::getline(in, line)) return rows;
  while (std::getline(in, line)) {
    std::vector<double>& x = rows.emplace_back();
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) x.push_back(std::stod(field));
  }
  return rows;
}

/// The case of a peer table's row: its first eleven columns.
inline Case case_of(const std::vector<double>& x) {
  return {{x[0], x[1], x[2], 0.0}, {x[3], x[4], x[5], 0.0}, {x[6], x[7], x[8], x[9], x[10]}};
}

}  // namespace takt::test
