#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "takt/coordinated/move.hpp"
#include "takt/kinematics/arm_kinematics.hpp"
#include "takt/sim/arm_model.hpp"

namespace takt {

/// A station the robot serves (docs/cell-spec.md): where the wafer centre sits, how far out the
/// blade is clear of it, and how high it places.
struct Station {
  std::string name;
  double theta = 0.0;         ///< [rad]
  double radius = 0.0;        ///< the wafer centre when at the station [mm]
  double clearance = 0.0;     ///< the blade is clear of the station for r ≤ clearance [mm]
  double z = 0.0;             ///< the placing height [mm]
  double stroke = 0.0;        ///< lift to pick, lower to place [mm]
  double process_time = 0.0;  ///< the wafer stays this long [s]
  /// The route's step the station serves: stations of one step are parallel, identical chambers
  /// (the file's default is the station's own name).
  std::string step;
  std::optional<double> max_wait;  ///< a processed wafer is picked within this [s] (residency limit)
  double valve_time = 0.0;         ///< the slit valve opens (or closes) in this long [s]; 0: no valve

  [[nodiscard]] const std::string& step_name() const { return step.empty() ? name : step; }
};

/// One blade of a dual-blade robot (docs/cell-spec.md, "Blades"): its own radial axis with the same
/// drive limits, θ and z shared with the other.
struct Blade {
  std::string name;     ///< "A" or "B"
  double angle = 0.0;   ///< [rad] its direction relative to θ: 0 (stacked) or π (back to back)
  double height = 0.0;  ///< [mm] its wafer plane above z
};

/// A dual-blade robot's blades, in the order its cell file names them.
inline constexpr std::size_t kBlades = 2;
inline constexpr std::array<std::string_view, kBlades> kBladeNames{"A", "B"};
/// A blade's angle within this of 0 or π is that angle (decimals of π in files) [rad].
inline constexpr double kBladeAngleTolerance = 1e-9;

/// The motors a frog-leg or SCARA arm's drives limit: the same both ways (a motor reverses).
inline constexpr std::size_t kMotors = 2;

/// A work cell: a robot with its drive limits and arm, the wafer it carries, its stations.
struct Cell {
  ArmModel arm;
  double home_radius = 0.0;  ///< fully retracted: r never goes below [mm]
  /// r, θ and z's drive limits; on a frog-leg or SCARA arm only z's (the motors rule r and θ).
  PerAxis<MotionLimits> limits;
  Kinematics kinematics;  ///< polar unless the file's [robot.kinematics] says otherwise
  /// Motors 1 and 2 of a frog-leg or SCARA arm (deceleration = acceleration, decel_jerk = jerk)
  /// [rad/s, rad/s², rad/s³].
  std::array<MotionLimits, kMotors> motor_limits{};
  std::optional<std::array<double, 2>> theta_range;  ///< θ stays within [lo, hi] when given
  SlipCondition wafer;
  std::vector<Station> stations;
  /// None: one blade (its plane at z, pointing along θ); else A and B, in this order.
  std::vector<Blade> blades;

  /// Throws InputError naming the field at fault ("station[2].clearance", …).
  void validate() const;
  /// The linkage whose motors the drives limit (what motor columns and checks take); none on a polar
  /// cell.
  [[nodiscard]] const Kinematics* linkage() const { return kinematics.polar() ? nullptr : &kinematics; }
  /// The stations of a step, in file order; InputError naming `field` and the steps otherwise.
  [[nodiscard]] std::vector<const Station*> step(std::string_view name, std::string_view field) const;
  /// The station of that name; InputError "FIELD: no station 'NAME' (stations: …)" otherwise.
  [[nodiscard]] const Station& station(std::string_view name, std::string_view field) const;
};

}  // namespace takt
