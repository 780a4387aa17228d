#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "takt/cell/cell.hpp"
#include "takt/choice.hpp"
#include "takt/design/nsga2_design.hpp"
#include "takt/ilc/learning_control.hpp"
#include "takt/physics/wafer.hpp"
#include "takt/profile/input_shaper.hpp"
#include "takt/profile/scurve.hpp"
#include "takt/sim/robot_model.hpp"

namespace takt {

/// Which of the paper's published profiles a move is compared against.
enum class PaperMove { kNone, kLinear, kRotation };

/// The names of a move's `paper` key.
inline constexpr Choices<PaperMove, 3> kPaperMoves{
    {{"linear", PaperMove::kLinear}, {"rotation", PaperMove::kRotation}, {"none", PaperMove::kNone}}};

/// One move of a study.
struct StudyMove {
  std::string name;
  double distance = 0.0;                          ///< [mm], or [rad] for a rotation
  double velocity = 0.0;                          ///< v_max, the velocity limit [unit/s]
  double motor_time_constant = 0.0;               ///< tc [s]
  std::optional<double> radius;                   ///< a rotation: the wafer centre's radius [mm]
  std::vector<int> degrees = {3, 5};              ///< symmetric Bezier designs
  std::optional<std::pair<int, int>> asymmetric;  ///< accel, decel degree of the asymmetric design
  PaperMove paper = PaperMove::kNone;
  [[nodiscard]] bool rotary() const { return radius.has_value(); }
  [[nodiscard]] std::string unit() const { return rotary() ? "rad" : "mm"; }
};

/// [cell.linkage]'s generations when none are given: the route on the frog-leg, two designs a leg (its
/// own and the scaled polar reference's), adds about 20 s to the study on two cores (docs/study.md).
inline constexpr int kStudyLinkageGenerations = 40;

/// The study's route again on a frog-leg or SCARA arm with the same stations (docs/study.md,
/// [cell.linkage]), beside the cell's own robot.
struct StudyLinkage {
  Cell cell;
  std::string file;  ///< relative to the study; empty: the built-in frog-leg (examples/cell_frogleg.toml)
  OptimizerOptions search;
};

/// [cell.cluster]'s defaults: the built-in cluster tool's route and a lot of 25; its searches at a
/// budget that keeps both sequences' cycles and lots within about 20 s on two cores (docs/study.md).
inline constexpr std::array<std::string_view, 5> kStudyClusterRoute = {"foup", "aligner", "etch", "cool",
                                                                       "foup"};
inline constexpr int kStudyClusterWafers = 25;
inline constexpr int kStudyClusterPopulation = 12;
inline constexpr int kStudyClusterGenerations = 30;

/// A cluster tool beside the study's cell (docs/study.md, [cell.cluster]): its route in the
/// single-blade backward sequence and in the dual-blade swap sequence, and a lot in each.
struct StudyCluster {
  Cell cell;
  std::string file;  ///< relative to the study; empty: the built-in cluster (examples/cluster.toml)
  std::vector<std::string> route;
  int wafers = kStudyClusterWafers;
  OptimizerOptions search;
};

/// The study's station transfers (docs/study.md, [cell]): a cell, the route its robot serves, and the
/// search each leg's design runs.
struct StudyCell {
  Cell cell;
  std::vector<std::string> route;
  std::string file;  ///< the cell file it was read from, relative to the study; empty: the built-in cell
  OptimizerOptions search;
  std::optional<StudyLinkage> linkage;  ///< none: the route on the cell's robot alone
  std::optional<StudyCluster> cluster;  ///< none: no cluster tool
};

/// A study (format in docs/study.md): the robot, the wafer, the moves and the settings of each step.
struct StudySpec {
  std::string title;
  Wafer wafer = kPaperWafer;  ///< decides the slip limits; carried by the linear moves' simulation
  double safety_factor =
      kDefaultSafetyFactor;  ///< on the slip thresholds, and the margin a profile must keep
  std::vector<StudyMove> moves;
  OptimizerOptions optimizer;
  double scurve_jerk_fraction = kDefaultJerkFraction;  ///< of the S-curves matched to the Bezier profiles
  InputShaper::Kind shaper = InputShaper::Kind::kZv;   ///< shapes the time-optimal comparator
  IlcSettings ilc;
  RobotModel robot;               ///< without its wafer (the study's wafer is added per linear move)
  std::optional<StudyCell> cell;  ///< none: no transfer section
};

/// "none", "linear", "rotation".
[[nodiscard]] constexpr std::string_view to_string(PaperMove move) {
  return name_of(kPaperMoves, move);
}

}  // namespace takt
