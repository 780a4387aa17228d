#pragma once

#include <array>
#include <utility>
#include <vector>

#include "takt/choice.hpp"
#include "takt/sim/robot_model.hpp"

namespace takt {

/// The directions of the end effector's tip deflection, and of the wafer acceleration that drives it:
/// radial (along the arm, a_r), tangential (across it, a_θ), vertical (z̈).
enum class Direction { kRadial, kTangential, kVertical };
inline constexpr std::size_t kDirectionCount = 3;
inline constexpr Choices<Direction, kDirectionCount> kDirections{{{"radial", Direction::kRadial},
                                                                  {"tangential", Direction::kTangential},
                                                                  {"vertical", Direction::kVertical}}};
inline constexpr std::array<Direction, kDirectionCount> kAllDirections{
    Direction::kRadial, Direction::kTangential, Direction::kVertical};

/// A mode's natural frequency against the arm's extension: (r [mm], f [Hz]) points in increasing r,
/// linear between them and held at the end values outside (one point: a constant frequency).
struct FrequencyCurve {
  std::vector<std::pair<double, double>> points{{0.0, ArmMode{}.frequency}};
  [[nodiscard]] double at(double r) const;
  [[nodiscard]] double lowest() const;
  [[nodiscard]] double highest() const;
  [[nodiscard]] bool constant() const { return points.size() == 1; }
};

/// One damped mode of the end effector (docs/cell-spec.md): its deflection d in `direction` obeys
/// d″ + 2ζω d′ + ω² d = −ω²·gain·u, u the wafer acceleration in `driven_by`, ω = 2π·f(r).
struct ArmModeSpec {
  Direction direction = Direction::kVertical;
  Direction driven_by = Direction::kVertical;
  FrequencyCurve frequency;
  double damping = ArmMode{}.damping;
  double gain = ArmMode{}.gain;  ///< static deflection per unit of u [mm per mm/s²]
};

/// A polar robot's three axes, each following its command through the same servo, and its arm.
struct ArmModel {
  double rate = RobotModel{}.rate;  ///< servo and simulation rate [Hz]
  ServoModel servo;
  std::vector<ArmModeSpec> modes{ArmModeSpec{}};
  double sensor_noise =
      RobotModel{}.sensor_noise;  ///< read for the robot file's keys; settling is noise-free
  SettlingSpec settling;

  /// Throws InputError naming the first field out of range ("mode[1].frequency", …).
  void validate() const;
};

/// A one-axis robot's servo, settling and modes as an arm's, every mode of constant frequency in
/// `direction` and driven by it (what makes a radial move on the arm the robot's own simulation).
[[nodiscard]] ArmModel arm_of(const RobotModel& robot, Direction direction);

[[nodiscard]] inline std::string_view to_string(Direction d) {
  return name_of(kDirections, d);
}

}  // namespace takt
