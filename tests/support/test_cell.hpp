#pragma once
// A small four-station cell for the cell tests: stations 90° apart, a soft vertical mode driven by
// the radial acceleration, and a quick search.
#include <numbers>
#include <string>

#include "takt/cell/cell.hpp"
#include "takt/design/nsga2_design.hpp"

namespace takt::test {

inline Cell test_cell() {
  Cell c;
  c.arm.rate = 2000.0;
  c.arm.modes = {{Direction::kVertical, Direction::kRadial, FrequencyCurve{{{250.0, 19.0}, {700.0, 12.0}}},
                  0.05, 0.001}};
  c.arm.settling.window = 4.0;
  c.home_radius = 250.0;
  c.limits[Axis::kR] = {800.0, 3000.0, 3000.0, 30000.0, 30000.0};
  c.limits[Axis::kTheta] = {4.0, 12.0, 12.0, 100.0, 100.0};
  c.limits[Axis::kZ] = {100.0, 1000.0, 1000.0, 20000.0, 20000.0};
  const double q = std::numbers::pi / 2.0;
  c.stations = {{"a", 0.0, 600.0, 420.0, 0.0, 5.0, 0.0},
                {"b", q, 640.0, 450.0, 30.0, 5.0, 1.0},
                {"c", 2 * q, 700.0, 480.0, 60.0, 8.0, 20.0},
                {"d", 3 * q, 620.0, 440.0, 10.0, 5.0, 0.0}};
  return c;
}

// Stations c and d (indices 2 and 3) serving step "c" as two chambers of `process_time` [s]. The step's
// name is built, not assigned from a literal: GCC 12 misreads that copy as an overflow.
inline Cell with_two_chambers(Cell c, double process_time) {
  const std::string step(1, 'c');
  for (const std::size_t i : {2, 3}) {
    c.stations[i].step = step;
    c.stations[i].process_time = process_time;
  }
  return c;
}

// The test cell's stations served by a frog-leg arm (equal links L = 320 mm, hand c = 100 mm, no pin
// offset: r = c + 2L·cos β) whose two motors allow 2 rad/s, 12 rad/s², 200 rad/s³.
inline constexpr double kTestLink = 320.0;
inline constexpr double kTestHand = 100.0;
inline constexpr MotionLimits kTestMotor = {2.0, 12.0, 12.0, 200.0, 200.0};

inline Cell frog_leg_test_cell() {
  Cell c = test_cell();
  c.kinematics =
      Kinematics(KinematicsKind::kFrogLeg,
                 {.upper_arm = kTestLink, .forearm = kTestLink, .hand = kTestHand, .fold_limit = 0.1});
  c.motor_limits = {kTestMotor, kTestMotor};
  return c;
}

// Where the schedule, not the legs' quality, is under test: the smallest search that designs them.
inline OptimizerOptions schedule_search() {
  return {.population = 8, .generations = 1, .seed = 3, .threads = 2};
}

inline OptimizerOptions quick_search() {
  return {.population = 12, .generations = 20, .seed = 3, .threads = 2};
}

}  // namespace takt::test
