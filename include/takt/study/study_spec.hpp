#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "takt/design/nsga2_design.hpp"
#include "takt/ilc/learning_control.hpp"
#include "takt/profile/input_shaper.hpp"
#include "takt/sim/robot_model.hpp"

namespace takt {

/// The wafer on the end effector: what decides the slip limits (Eq 6 and Eq 12–13) and the wafer the
/// simulation carries.
struct StudyWafer {
  double friction_coefficient = 0.21;
  double safety_factor = 1.2;
  double mass = 0.128;              ///< [kg]
  double tilt_accel_deg = 0.03711;  ///< end-effector droop before accelerating (Table 8) [deg]
  double tilt_decel_deg = 0.07433;  ///< after decelerating [deg]
  double drag = 0.0;                ///< [N]
};

/// Which of the paper's published profiles a move is compared against.
enum class PaperMove { kNone, kLinear, kRotation };

/// One move of a study.
struct StudyMove {
  std::string name;
  double distance = 0.0;                          ///< [mm], or [rad] for a rotation
  double max_velocity = 0.0;                      ///< v_max [unit/s]
  double motor_time_constant = 0.0;               ///< tc [s]
  std::optional<double> radius;                   ///< a rotation: the wafer centre's radius [mm]
  std::vector<int> degrees = {3, 5};              ///< symmetric Bezier designs
  std::optional<std::pair<int, int>> asymmetric;  ///< accel, decel degree of the asymmetric design
  PaperMove paper = PaperMove::kNone;
  [[nodiscard]] bool rotary() const { return radius.has_value(); }
  [[nodiscard]] std::string unit() const { return rotary() ? "rad" : "mm"; }
};

/// A study (format in docs/study.md): the robot, the wafer, the moves and the settings of each step.
struct StudySpec {
  std::string title;
  StudyWafer wafer;
  std::vector<StudyMove> moves;
  OptimizerOptions optimizer;
  double scurve_jerk_fraction = 2.0 / 3.0;            ///< of the S-curves matched to the Bezier profiles
  InputShaper::Kind shaper = InputShaper::Kind::kZv;  ///< shapes the time-optimal comparator
  IlcSettings ilc;
  RobotModel robot;  ///< without its wafer (the study's wafer is added per linear move)
};

/// The built-in study: the paper's robot and moves (the text of examples/study.toml).
[[nodiscard]] std::string_view default_study_text();
[[nodiscard]] StudySpec default_study_spec();

/// Throws InputError whose message starts with `source` and names the key at fault. A robot file
/// named by `robot_file` is read relative to `base_folder`.
[[nodiscard]] StudySpec parse_study_spec(std::string_view toml_text, std::string_view source,
                                         const std::filesystem::path& base_folder = {});
[[nodiscard]] StudySpec load_study_spec(const std::filesystem::path& path);

/// The study file that reads back as `spec`, every setting written out (the robot inline).
[[nodiscard]] std::string format_study_spec(const StudySpec& spec);

/// "none", "linear", "rotation".
[[nodiscard]] std::string_view to_string(PaperMove move);

}  // namespace takt
