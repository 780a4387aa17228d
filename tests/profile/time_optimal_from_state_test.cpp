// The time-optimal motion from any state (docs/method.md, "Motion from any state"), checked without
// the code under test's own formulas: the end state, the limits and the position as the integral of
// the velocity come from the phases integrated here; durations are checked against today's
// rest-to-rest closed form and against a peer online generator's stored results.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/input_error.hpp"
#include "support/random_cases.hpp"
#include "support/tolerances.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

// The contract: the end within 1e-8, the limits within 1e-9, both relative.
constexpr double kEndClosure = 1e-8;
constexpr double kLimitClosure = 1e-9;
// A peer's duration is matched to this share, or beaten.
constexpr double kPeerAgreement = 1e-8;

double relative_gap(double x, double target) {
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
Integrated integrate(const JerkTrajectory& trajectory, const StateLimits& l) {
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
        test::kRoundoff * std::max(1.0, std::abs(integral)) * 1e3)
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

void expect_reaches_within_limits(const Case& c, const JerkTrajectory& trajectory) {
  const Integrated run = integrate(trajectory, c.limits);
  ASSERT_EQ(run.broken, "");
  EXPECT_LE(relative_gap(run.end.position, c.target.position), kEndClosure);
  EXPECT_LE(relative_gap(run.end.velocity, c.target.velocity), kEndClosure);
  EXPECT_LE(relative_gap(run.end.acceleration, c.target.acceleration), kEndClosure);
  const State past = trajectory.at(trajectory.duration() + 1.0);  // holds the target's acceleration
  EXPECT_NEAR(past.acceleration, c.target.acceleration,
              kEndClosure * std::max(1.0, std::abs(c.target.acceleration)));
}

TEST(TimeOptimalFromState, RestToRestEqualsTheClosedFormProfile) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> distance(1e-3, 50.0), limit(0.08, 16.0);
  for (int i = 0; i < 20000; ++i) {
    const MotionLimits m{limit(random), limit(random), limit(random), limit(random), 0.0};
    const MotionLimits rest{m.velocity, m.acceleration, m.deceleration, m.jerk, m.jerk};
    const double d = distance(random);
    const double expected = time_optimal_profile(d, rest).duration();
    const JerkTrajectory any =
        time_optimal_profile(State{}, State{d, 0.0, 0.0, 0.0},
                             StateLimits{m.velocity, -m.velocity, m.acceleration, -m.deceleration, m.jerk});
    ASSERT_NEAR(any.duration(), expected, test::kRoundoff * expected) << "case " << i;
    EXPECT_EQ(any.brake_duration(), 0.0);
  }
}

TEST(TimeOptimalFromState, RandomStatesReachTheTargetWithinTheLimits) {
  CaseDraw draw(20261224);
  const int cases = test::random_cases();
  for (int i = 0; i < cases; ++i) {
    const Case c = draw.next();
    SCOPED_TRACE("case " + std::to_string(i));
    expect_reaches_within_limits(c, time_optimal_profile(c.start, c.target, c.limits));
    if (HasFatalFailure()) return;
  }
}

// A peer online generator's durations on cases drawn as above with another seed (its release 0.17.3,
// its calculate() from each case, only the cases it solved): takt matches each or is shorter.
TEST(TimeOptimalFromState, MatchesOrBeatsAPeerGeneratorsDurations) {
  std::ifstream in(std::string(TAKT_EXAMPLES_DIR) + "/../tests/data/time_optimal/peer_durations.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<double> x;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) x.push_back(std::stod(field));
    ASSERT_EQ(x.size(), 12u);
    const Case c{{x[0], x[1], x[2], 0.0}, {x[3], x[4], x[5], 0.0}, {x[6], x[7], x[8], x[9], x[10]}};
    const JerkTrajectory t = time_optimal_profile(c.start, c.target, c.limits);
    EXPECT_LE(t.duration(), x[11] * (1 + kPeerAgreement)) << line;
    expect_reaches_within_limits(c, t);
    ++rows;
  }
  EXPECT_GT(rows, 100);
}

// The peer generator fails on these two (its issue tracker); takt reaches both.
TEST(TimeOptimalFromState, SolvesCasesAPeerGeneratorFailsOn) {
  const std::vector<Case> cases = {
      {{1.1032599505208334, 0.36337812500000005, 0.8525, 0.0},
       {2.9033375720687795, 0.3477303818980908, -0.833942902, 0.0},
       {1, -1, 1, -1, 1}},
      {{-3.446, 0.551, 2.159, 0.0}, {1.382, 2.516, -2.2, 0.0}, {3, -3, 4, -4, 5}},
  };
  for (const Case& c : cases)
    expect_reaches_within_limits(c, time_optimal_profile(c.start, c.target, c.limits));
}

TEST(TimeOptimalFromState, AStartOutsideTheLimitsBrakesFirst) {
  const StateLimits l{1.0, -1.0, 1.0, -1.0, 2.0};
  const Case above{{0.0, 1.8, 0.0, 0.0}, {3.0, 0.0, 0.0, 0.0}, l};
  const JerkTrajectory t = time_optimal_profile(above.start, above.target, above.limits);
  EXPECT_GT(t.brake_duration(), 0.0);
  EXPECT_LE(t.phases().size(), 9u);
  expect_reaches_within_limits(above, t);
  // The brake lowers the acceleration at full jerk and holds it at its limit until the velocity is
  // back at v_max: 0.5 s of jerk to −1, then a hold while 0.8 − 0.25 is shed at 1 unit/s².
  EXPECT_NEAR(t.brake_duration(), 0.5 + 0.55, 1e-12);
  const Case accelerating{{0.0, 0.0, 1.6, 0.0}, {-2.0, 0.0, 0.0, 0.0}, l};
  expect_reaches_within_limits(accelerating,
                               time_optimal_profile(accelerating.start, accelerating.target, l));
}

// Over 2·10⁶ s at up to 10⁴ unit/s the states pass 10¹⁰: the double cannot end within 1e-8 of a target
// of size 20. Refused, not returned short of it.
TEST(TimeOptimalFromState, RefusesAMotionBeyondThePrecisionOfADouble) {
  const StateLimits l{7904.4511617425314, -7904.4511617425314, 0.0096875792763571889, -0.0096875792763571889,
                      16174.74048730793};
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile({58.275192785135076, -9781.3434070084513, 0.0043443956671537611, 0.0},
                                   {19.629722870888351, 2835.4430802556026, 0.0079431325910330804, 0.0}, l);
      },
      {"target", "double precision"});
}

TEST(TimeOptimalFromState, ATargetAlreadyReachedTakesNoTime) {
  const State s{1.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(time_optimal_profile(s, s, {1, -1, 1, -1, 1}).duration(), 0.0);
}

TEST(TimeOptimalFromState, RefusesBadInputNamingTheField) {
  const StateLimits l{1, -1, 1, -1, 1};
  const State rest{};
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile({std::nan(""), 0, 0, 0}, rest, l);
      },
      {"start.position"});
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, {0, 0, INFINITY, 0}, l);
      },
      {"target.acceleration"});
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, rest, {1, 0.5, 1, -1, 1});
      },
      {"limits.v_min"});
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, rest, {1, -1, -1, -1, 1});
      },
      {"limits.a_max"});
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, rest, {1, -1, 1, -1, 0});
      },
      {"limits.j_max"});
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, {1, 2, 0, 0}, l);
      },
      {"target.velocity", "2"});
  // Arriving at 0.9 unit/s while decelerating at 0.8 means 0.9 + 0.8²/2 = 1.22 > v_max just before.
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, {1, 0.9, -0.8, 0}, l);
      },
      {"target.acceleration", "v_max"});
}

}  // namespace
}  // namespace takt
