#pragma once

#include <string>
#include <vector>

#include "takt/choice.hpp"
#include "takt/design/design_problem.hpp"
#include "takt/sim/settling_model.hpp"

namespace takt {

/// The lower end of a move-and-settle design's box, as a share of each limit: slower than this is
/// never a move-and-settle optimum.
inline constexpr double kLowestLimitShare = 0.05;

/// How a design's move-and-settle is scored over an uncertain arm (beyond the paper).
struct RobustRange {
  double frequency_lo = 1.0;  ///< multiples of each mode's nominal frequency
  double frequency_hi = 1.0;
  std::optional<std::pair<double, double>> damping;  ///< absolute ζ range; none: each mode's own
  enum class Mode { kWorst, kMean } mode = Mode::kWorst;
  int points = 7;          ///< frequencies sampled across the range (both ends included)
  int damping_points = 3;  ///< dampings sampled across the damping range (both ends included)
};

/// The names of `[robust] mode`.
inline constexpr Choices<RobustRange::Mode, 2> kRobustModes{
    {{"worst", RobustRange::Mode::kWorst}, {"mean", RobustRange::Mode::kMean}}};

/// The move-and-settle objective of a design: the nominal robot, and when robust, the grid of
/// robot variants it is scored on. Each evaluation samples the profile once for all variants. A
/// robot's move-and-settle is its mean over the laser noise (mean_noisy_move_and_settle(),
/// docs/design-spec.md, "Move-and-settle designs"): what `takt simulate`'s repeats estimate.
class SettlingObjective {
 public:
  /// What the second objective is set against: peak jerk, or the robust move-and-settle.
  enum class Against { kJerk, kRobustness };

  SettlingObjective(const RobotModel& robot, std::optional<RobustRange> robust, Against against);

  struct Score {
    double nominal = 0.0;  ///< mean move-and-settle on the nominal robot [s]
    double robust = 0.0;   ///< worst or mean over the variants (= nominal without a range) [s]
  };
  [[nodiscard]] Score score(const Profile& profile) const;

  /// A candidate's settling figures: when `e` is feasible, its move_and_settle and objectives from
  /// the profile's score and e.peak_jerk; nothing otherwise.
  void score_into(const Profile& profile, DesignEvaluation& e) const;

  /// The objectives (f1, f2) given the score and the peak jerk: (robust, jerk) or (nominal, robust).
  [[nodiscard]] std::array<double, 2> objectives(const Score& s, double peak_jerk) const;
  /// Names of f1 and f2 (the first columns of pareto.csv).
  [[nodiscard]] std::array<std::string, 2> names() const;

  [[nodiscard]] const SettlingModel& nominal() const { return variants_.front(); }
  [[nodiscard]] const std::optional<RobustRange>& robust() const { return robust_; }
  [[nodiscard]] Against against() const { return against_; }

 private:
  std::vector<SettlingModel> variants_;  ///< the nominal robot first
  std::optional<RobustRange> robust_;
  Against against_;
  double shortest_period_ = INFINITY;
};

/// The names of `optimizer.against`.
inline constexpr Choices<SettlingObjective::Against, 2> kAgainstChoices{
    {{"jerk", SettlingObjective::Against::kJerk}, {"robustness", SettlingObjective::Against::kRobustness}}};

/// The robot with every mode's frequency multiplied by `multiple` (and damping set, when given).
[[nodiscard]] RobotModel robot_variant(const RobotModel& robot, double multiple,
                                       std::optional<double> damping);

/// Settling time against frequency: the profile on the robot with its modes' frequencies scaled by
/// each multiple (the sensitivity curve input-shaping tools show).
struct SensitivityPoint {
  double multiple = 1.0;
  double frequency = 0.0;  ///< the first mode's [Hz]
  SettlingPrediction prediction;
};
[[nodiscard]] std::vector<SensitivityPoint> settling_sensitivity(const Profile& profile,
                                                                 const RobotModel& robot, double lo = 0.5,
                                                                 double hi = 1.5, int points = 41);

}  // namespace takt
