#pragma once
// The study's steps: each computes into the MoveStudy model (or its own result) and writes no text
// but its progress line. run_study calls them in order; the report's sections read what they found.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "move_study.hpp"
#include "takt/calibration/calibration.hpp"
#include "takt/cell/cycle.hpp"
#include "takt/cell/lot.hpp"
#include "takt/design/bezier_design.hpp"
#include "takt/design/quintic_jerk_experiment.hpp"
#include "takt/design/response_surface.hpp"
#include "takt/study/study.hpp"

namespace takt::study {

/// A move's study before any step: its slip limits and the robot as the move sees it.
[[nodiscard]] MoveStudy start_move(const StudySpec& spec, const StudyMove& move);

/// Adds a candidate: its exact metrics and its slip margin against the move's real thresholds.
Candidate& add_candidate(MoveStudy& m, std::string name, const CandidateKey& key, Origin origin,
                         Profile profile, std::optional<double> paper_settling = std::nullopt);

/// The design limits of a move under slip limits `slip`.
[[nodiscard]] DesignLimits design_limits(const StudyMove& move, const SlipLimits& slip);

/// Step 1: the paper's published profiles and the symmetric NSGA-II designs per degree.
void add_designs(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress);
/// Step 3: the asymmetric design by the paper's method and jointly.
void add_asymmetric_designs(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress);
/// Step 2: the matched S-curves, the time-optimal S-curve and its shaped form.
void add_comparators(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress);
/// Step 7: the Bezier and time-optimal designs for move-and-settle, nominal and robust.
void add_settle_designs(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress);
/// Section 7's shaped designs (a trapezoid through any shaper; a shaped time-optimal S-curve for the
/// worst case over ±20 %) and the hand-built shaped comparators (after add_comparators).
void add_shaped_settle_designs(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress);
/// Step 4: every candidate on the simulated robot, its residual spectra and band energies.
void simulate_candidates(MoveStudy& m, const StudyProgress& progress);
/// Step 4's verdicts: which candidates qualify and which one is recommended.
void recommend(const StudySpec& spec, MoveStudy& m);
/// Step 5: ILC on the Bezier candidates of degree ≤ 5 (the paper's, or the designs without them).
void learn(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress);

/// Step 6's findings: the quintic peak-jerk experiment and its two fits.
struct ResponseSurfaceStudy {
  std::vector<JerkExperimentRun> runs;
  ResponseSurface full;    ///< the full quadratic
  ResponseSurface pooled;  ///< the pooled model
};
/// Step 6: the paper's response-surface experiment.
[[nodiscard]] ResponseSurfaceStudy run_response_surface(const StudyProgress& progress);

/// Step 8's findings: the cell's cycle, every leg designed against its sequential transfer.
/// The route on [cell.linkage]'s frog-leg or SCARA arm, and the cell's own designs held against that
/// arm's motors as they are (what running them there would ask).
struct LinkageStudy {
  const StudyLinkage* spec = nullptr;
  CycleResult cycle;
  /// Per leg of the cell's cycle, its design's worst motor-limit ratio on the linkage; none where the
  /// motion leaves the linkage's reach (`unavailable` says why).
  std::vector<std::optional<double>> polar_leg_ratio;
  std::optional<double> polar_cycle_ratio;
  std::optional<std::string> unavailable;
};

/// A sequence's lot on [cell.cluster]'s tool (its steady cycle within), or why it has none.
struct ClusterSequence {
  Sequence sequence = Sequence::kBackward;
  std::optional<LotResult> lot;
  std::string unavailable;
};

/// Step 8's cluster tool: its route in the backward and the swap sequence, a lot in each, and the
/// sequence whose lot is the shorter (`auto`'s choice).
struct ClusterStudy {
  const StudyCluster* spec = nullptr;
  std::array<ClusterSequence, 2> sequences;  ///< backward, swap
  std::optional<Sequence> faster;
};

struct CellStudy {
  const StudyCell* spec = nullptr;
  CycleResult cycle;
  std::optional<std::size_t>
      plotted;          ///< in cycle.legs: the route's first loaded leg, which the figures show
  ArmRun designed_arm;  ///< its verified arm runs with their time series
  ArmRun sequential_arm;
  std::optional<LinkageStudy> linkage;  ///< with [cell.linkage]
  std::optional<ClusterStudy> cluster;  ///< with [cell.cluster]
};
/// Step 8: the cell's route as a single-blade robot serves it (none without a [cell] table).
[[nodiscard]] std::optional<CellStudy> study_cell(const StudySpec& spec, const StudyProgress& progress);
/// Step 8's cluster tool: both sequences' lots (a sequence the tool cannot run is unavailable, with
/// why). Throws InputError when neither runs.
[[nodiscard]] ClusterStudy study_cluster(const StudyCluster& spec, const StudyProgress& progress);

/// A parameter of a model family and the box the ordering search covers (log: searched in log₁₀).
struct FamilyBox {
  std::string parameter;  ///< a robot-file key (docs/calibration.md)
  double lo = 0.0;
  double hi = 0.0;
  bool log = true;
  double neutral = 0.0;  ///< where a richer family's extra number leaves the simpler family's model
};

/// Step 9's findings for one model family: its best fit to Table 6's settling times, and the least
/// settling(quintic) − settling(cubic) a global search over its box finds, the cubic held at its
/// measured time (the paper: −116 ms).
struct FamilyCalibration {
  std::string name;
  std::vector<FamilyBox> box;
  CalibrationResult fit;
  /// The least quintic − cubic settling time the search found with the cubic settling within
  /// cubic_tolerance of the paper's [s] (inf: not both settled there).
  double best_gap = 0.0;
  double cubic_tolerance = 0.0;              ///< [s]
  bool reproduces = false;                   ///< the quintic faster, the cubic as measured
  RobotModel best_robot;                     ///< where the search found it
  std::vector<double> fit_point, gap_point;  ///< the searches' best points (log₁₀ where the box says)
  std::vector<std::optional<double>> best_settling;  ///< the Table 6 profiles on that robot [s]
  long long evaluations = 0;
};

/// Step 9: the Table 6 profiles (those with a measured settling time) and each family's findings.
struct CalibrationStudy {
  std::vector<const Candidate*> profiles;
  std::size_t cubic = 0, quintic = 0;  ///< the paper's cubic and quintic Bezier among them
  std::vector<FamilyCalibration> families;
};

/// Table 6's settling times are means of 10 runs; their standard uncertainty as the fit takes it [s].
inline constexpr double kTable6SettlingStd = 0.010;

/// Step 9 on the first move with the paper's measured settling times (none: no such move).
[[nodiscard]] std::optional<CalibrationStudy> study_calibration(const StudySpec& spec,
                                                                const std::vector<MoveStudy>& moves,
                                                                const StudyProgress& progress);
/// One family of step 9; `simpler`: a family this one holds, whose findings seed its searches (its
/// box a prefix of this one's).
[[nodiscard]] FamilyCalibration calibrate_family(const StudySpec& spec, const std::string& name,
                                                 const std::vector<FamilyBox>& box,
                                                 const std::vector<const Candidate*>& profiles,
                                                 std::size_t cubic, std::size_t quintic,
                                                 const FamilyCalibration* simpler = nullptr);

/// The robust range the study's move-and-settle designs and tables use: ±20 % of the frequency.
[[nodiscard]] RobustRange study_robust_range();

}  // namespace takt::study
