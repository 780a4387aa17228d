#pragma once
// The typed model of one move's study: the candidates the steps add and evaluate, and what the
// report's sections read. Steps (study_steps.hpp) write it; sections (study_sections.hpp) only read.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "paper_reference.hpp"
#include "takt/choice.hpp"
#include "takt/design/nsga2_design.hpp"
#include "takt/ilc/learning_control.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/physics/slip.hpp"
#include "takt/profile/profile.hpp"
#include "takt/sim/robot_model.hpp"
#include "takt/sim/simulation.hpp"
#include "takt/sim/spectrum.hpp"
#include "takt/study/study_spec.hpp"

namespace takt::study {

// What the study reads off every simulation (docs/method.md §5), for the steps and the sections.
inline constexpr double kWideBand[2] = {11.5, 12.5};    ///< Hz, the paper's Riemann sum (§3.3)
inline constexpr double kNarrowBand[2] = {11.9, 12.1};  ///< Hz, Table 7
inline constexpr double kSpectrumResolution = kProfileSpectrumResolution;  ///< Hz, zero padding
inline constexpr double kInputRate = kProfileSpectrumRate;  ///< Hz, sampling of the input profiles' spectra

/// Where a candidate comes from: the paper's published parameters, one of the study's designs, or a
/// comparator built to match them.
enum class Origin { kPaper, kDesign, kComparator };

/// The origins' words in tables and summary.json.
inline constexpr Choices<Origin, 3> kOrigins{
    {{"paper", Origin::kPaper}, {"design", Origin::kDesign}, {"comparator", Origin::kComparator}}};

/// The origin's word in tables and summary.json.
[[nodiscard]] std::string_view to_string(Origin origin);

/// What a candidate is, independent of how it is labelled.
enum class Role {
  kPublished,                ///< a profile of the paper's Table 5 or 9
  kSymmetricDesign,          ///< the knee of a degree's NSGA-II design
  kAsymmetricPaperMethod,    ///< the accel/decel design by the paper's method
  kAsymmetricJoint,          ///< the accel/decel design optimised jointly
  kMatchedSCurve,            ///< the S-curve matched to a Bezier profile of `degree`
  kTimeOptimal,              ///< the time-optimal S-curve under the slip limits
  kShapedTimeOptimal,        ///< that S-curve through the study's input shaper
  kSettleDesign,             ///< the Bezier design for nominal move-and-settle
  kRobustSettleDesign,       ///< the Bezier design for the worst move-and-settle over a drift
  kTimeOptimalSettleDesign,  ///< the time-optimal S-curve designed for move-and-settle
};

/// A candidate's typed key: its role and, where a role has one per degree, the degrees.
struct CandidateKey {
  Role role;
  int degree = 0;        ///< the accel (or only) degree, 0 where the role has none
  int decel_degree = 0;  ///< a published asymmetric profile's decel degree, 0 otherwise
  friend bool operator==(const CandidateKey&, const CandidateKey&) = default;
};

/// Why a candidate is or is not recommended, with the numbers that decided it.
struct Verdict {
  enum class Kind {
    kUnjudged,     ///< not judged yet
    kSlipMargin,   ///< its slip margin is under the required safety factor
    kWaferSlips,   ///< the simulated wafer slips
    kNotSettled,   ///< it does not settle within the window
    kEligible,     ///< it qualifies
    kRecommended,  ///< it qualifies and has the shortest move-and-settle
  };
  Kind kind = Kind::kUnjudged;
  double value = 0.0;     ///< the slip margin, or the wafer's slip [mm]
  double required = 0.0;  ///< the safety factor asked for (kSlipMargin)
  [[nodiscard]] bool eligible() const { return kind == Kind::kEligible || kind == Kind::kRecommended; }
};

/// The verdict as the simulation table and summary.json word it.
[[nodiscard]] std::string verdict_text(const Verdict& verdict);

/// One profile the study compares.
struct Candidate {
  std::string name;  ///< its label in tables and figures
  CandidateKey key;
  Origin origin = Origin::kDesign;
  const paper::PublishedProfile* published = nullptr;  ///< the paper's entry (Origin::kPaper)
  Profile profile;
  ProfileMetrics metrics;
  double peak_slip_acceleration = 0.0;   ///< rotation: max √(α²+ω⁴) [rad/s²]
  double slip_factor = 0.0;              ///< the real thresholds over the peaks: the safety factor kept
  std::optional<double> paper_settling;  ///< the paper's measured settling time [s]
  SimulationResult sim;
  Spectrum residual_spectrum;
  double residual_wide = 0.0;    ///< residual energy in the paper's wide band
  double residual_narrow = 0.0;  ///< and in Table 7's narrow band
  double input_narrow = 0.0;     ///< the commanded velocity's energy in the narrow band
  Verdict verdict;
};

/// A move's thresholds: the paper's symmetric design limit (Eq 6), the real thresholds (no safety
/// factor) and the limits with it, in the move's unit.
struct MoveLimits {
  SlipLimits design;
  SlipLimits real;
  SlipLimits safe;
  double radius = 1.0;  ///< a rotation's wafer radius [mm]; 1 for a linear move
};

/// One ILC run on a candidate, and the simulation of its learnt input.
struct LearningRun {
  std::size_t candidate = 0;  ///< index into MoveStudy::candidates
  IlcRun run;
  SimulationResult sim;
};

/// One of section 7's shaped profiles: a shaped move-and-settle design or a hand-built shaped
/// comparator. They are compared there by move-and-settle alone, not among the candidates.
struct ShapedEntry {
  std::string name;
  Origin origin = Origin::kDesign;
  Profile profile;
};

/// Everything the study finds for one move.
struct MoveStudy {
  const StudyMove* move = nullptr;
  MoveLimits limits;
  RobotModel robot;  ///< the robot as the move sees it
  std::vector<Candidate> candidates;
  std::vector<std::pair<int, DesignResult>> designs;  ///< symmetric fronts, by degree
  std::vector<std::pair<std::string, DesignResult>> asymmetric_fronts;
  std::vector<LearningRun> learning;
  std::vector<ShapedEntry> shaped;  ///< section 7's shaped designs and comparators
  std::optional<std::size_t> recommended;
};

/// The candidate with `key`, or null.
[[nodiscard]] const Candidate* find(const MoveStudy& m, const CandidateKey& key);

/// The paper's published profiles for the move, or null when it is not one of the paper's.
[[nodiscard]] const std::vector<paper::PublishedProfile>* published(const StudyMove& move);

/// "cubic", "quintic", "septic", else "degree-N".
[[nodiscard]] std::string degree_name(int degree);

}  // namespace takt::study
