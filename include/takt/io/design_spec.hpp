#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "takt/design/bezier_design.hpp"
#include "takt/design/nsga2_design.hpp"
#include "takt/design/settling_objective.hpp"

namespace takt {

/// A design spec (format in docs/design-spec.md): the move, its limits, the ramp boxes and the
/// optimizer settings.
struct DesignSpec {
  DesignLimits limits;
  RampDesignBounds accel;
  std::optional<RampDesignBounds> decel;
  OptimizerOptions optimizer;
  std::optional<double> radius;  ///< rotary moves: wafer centre radius [mm]; limits are then on α
  /// How an asymmetric design is made: both ramps optimised together ("joint"), or the paper's way
  /// (§4.2: the accel design's knee plus the decel front's design at the same velocity, "paper").
  enum class DecelMethod { kJoint, kPaper } decel_method = DecelMethod::kJoint;
  /// The peak-jerk objective: exact ("exact"), or the paper's pooled response surface of the
  /// quintic experiment ("response-surface", symmetric quintic designs).
  enum class JerkModel { kExact, kResponseSurface } jerk_model = JerkModel::kExact;
  /// What f1 is (beyond the paper): travel time ("jerk": f2 the peak jerk, the paper's design), or
  /// move-and-settle on the robot ("move-and-settle", f2 per `against`).
  enum class Objective { kJerk, kMoveAndSettle } objective = Objective::kJerk;
  /// The kind designed: Bezier ramps (the paper's), or a time-optimal S-curve whose limits are the
  /// variables ("time-optimal", move-and-settle only).
  enum class ProfileKind { kBezier, kTimeOptimal } profile = ProfileKind::kBezier;
  SettlingObjective::Against against = SettlingObjective::Against::kJerk;
  std::optional<std::string> robot_file;  ///< move-and-settle: the robot (the built-in robot when absent)
  std::optional<RobustRange> robust;      ///< move-and-settle over a frequency / damping range
};

/// One move of a design batch: its folder name and its spec.
struct NamedDesignSpec {
  std::string name;
  DesignSpec spec;
};

/// A design file: one spec, or a batch (a `[[move]]` array, each move a spec of its own with a
/// `name`; the file's other keys are defaults every move starts from).
struct DesignInput {
  bool batch = false;
  std::vector<NamedDesignSpec> moves;  ///< one unnamed move when not a batch
};

/// Throws InputError whose message starts with `source` and names the key at fault.
[[nodiscard]] DesignSpec parse_design_spec(std::string_view toml_text, std::string_view source);
[[nodiscard]] DesignSpec load_design_spec(const std::filesystem::path& path);
[[nodiscard]] DesignInput parse_design_input(std::string_view toml_text, std::string_view source);
[[nodiscard]] DesignInput load_design_input(const std::filesystem::path& path);

}  // namespace takt
