// Step 9: the robot model calibrated to the paper's Table 6, and a global search for its ordering.
#include <algorithm>
#include <cmath>
#include <functional>

#include "../study_steps.hpp"
#include "takt/design/population_search.hpp"
#include "takt/error.hpp"
#include "takt/sim/settling_model.hpp"

namespace takt::study {
namespace {

// Table 6's S-curves settle in 811–917 ms: the calibration watches at least this long [s].
constexpr double kTable6Window = 1.5;
// The local fit from the global search's best point needs few starts.
constexpr int kFitStarts = 4;
// The searches (the fit's global stage, the ordering): SaDE over the family's box, kSearchPopulations
// populations of this size and length.
// Their length is this share of the study's NSGA-II generations (250 → 30), at least kFewestGenerations.
constexpr int kSearchPopulation = 16;
constexpr double kSearchGenerationShare = 0.12;
constexpr int kFewestGenerations = 3;
// An objective the settling model cannot evaluate (a repeated eigenvalue) counts as this bad.
constexpr double kUnevaluated = 1e6;
// The ordering search holds the cubic's settling time at the paper's within kCubicTolerance, so that
// the question is the paper's (a quintic faster than a cubic that settles in 478 ms) and not met by
// a residual too small to leave the band: beyond the tolerance, each second costs this many.
constexpr double kCubicTolerance = 0.05;  // [s]
constexpr double kAnchorPenalty = 2.0;
// The searches sample each profile once, for robots down to this shortest period [s] (the boxes'
// fastest servo pole, Kp 300 /s with a 0.5 ms lag, has 3.85 ms); a faster robot is sampled anew.
constexpr double kSearchPeriod = 3.5e-3;

// The torque-driven family's box: arms up to this many times the motor's inertia.
constexpr double kLargestStudiedInertiaRatio = 10.0;
// The second mode a richer family adds, where its fit starts.
constexpr ArmMode kSecondModeStart{.frequency = 30.0, .damping = 0.02, .gain = 0.0005};

std::vector<FamilyBox> base_box() {
  return {{"servo.position_gain", 10.0, 300.0, true},
          {"servo.motor_time_constant", 0.0005, 0.03, true},
          {"mode.damping", 0.002, 0.2, true},
          {"mode.gain", 1e-4, 2e-2, true}};
}

// The families: the built-in robot's (one acceleration-driven mode, no feed-forward), with the
// velocity feed-forward free, with a second mode, and with the mode behind a compliant transmission
// (driven by the motor torque, its reaction on the motor; docs/robot-model.md).
std::vector<std::pair<std::string, std::vector<FamilyBox>>> families() {
  auto feed_forward = base_box();
  feed_forward.push_back({"servo.velocity_feedforward", 0.0, 1.0, false});
  auto torque_driven = base_box();
  torque_driven.push_back({"mode.inertia_ratio", 0.0, kLargestStudiedInertiaRatio, false});
  auto second_mode = base_box();
  second_mode.push_back({"mode[2].frequency", 15.0, 60.0, false, kSecondModeStart.frequency});
  second_mode.push_back({"mode[2].damping", 0.002, 0.2, true, kSecondModeStart.damping});
  second_mode.push_back({"mode[2].gain", -1e-2, 1e-2, false, 0.0});
  return {{"one mode (the built-in family)", base_box()},
          {"one mode + velocity feed-forward", feed_forward},
          {"two modes", second_mode},
          {"one mode driven by motor torque", torque_driven}};
}

RobotModel family_robot(const StudySpec& spec, const std::vector<FamilyBox>& box) {
  RobotModel robot = spec.robot;
  robot.wafer.reset();
  robot.settling.window = std::max(robot.settling.window, kTable6Window);
  const bool second = std::any_of(box.begin(), box.end(),
                                  [](const FamilyBox& b) { return b.parameter.starts_with("mode[2]"); });
  if (second && robot.modes.size() < 2) robot.modes.push_back(kSecondModeStart);
  return robot;
}

// A family's robots over its box: x in the search's coordinates (log₁₀ where the box says so), and
// each Table 6 profile sampled once for the settling model.
class FamilyModel {
 public:
  FamilyModel(const StudySpec& spec, const std::vector<FamilyBox>& box,
              const std::vector<const Candidate*>& profiles)
      : robot_(family_robot(spec, box)), box_(box) {
    for (const FamilyBox& b : box) free_.push_back(RobotParameter(b.parameter, robot_).within(b.lo, b.hi));
    for (const Candidate* c : profiles) samples_.push_back(command_samples(c->profile, kSearchPeriod));
    profiles_ = profiles;
  }

  [[nodiscard]] RobotModel robot_at(const std::vector<double>& x) const {
    RobotModel r = robot_;
    for (std::size_t i = 0; i < box_.size(); ++i) free_[i].set(r, box_[i].log ? std::pow(10.0, x[i]) : x[i]);
    return r;
  }
  /// Each profile's settling time on the robot at x, beyond the window where its envelope meets the band.
  [[nodiscard]] std::vector<double> settling_at(const std::vector<double>& x) const {
    const SettlingModel model(robot_at(x));
    const double period = model.shortest_period();
    std::vector<double> t;
    for (std::size_t i = 0; i < profiles_.size(); ++i) {
      const SettlingPrediction p =
          period < kSearchPeriod ? model.predict(profiles_[i]->profile) : model.predict(samples_[i]);
      t.push_back(p.settling_time.value_or(p.envelope_settling));
    }
    return t;
  }
  [[nodiscard]] SearchProblem problem(std::function<double(const std::vector<double>&)> objective) const {
    SearchProblem search{std::move(objective), {}, {}};
    for (const FamilyBox& b : box_) {
      search.lower.push_back(b.log ? std::log10(b.lo) : b.lo);
      search.upper.push_back(b.log ? std::log10(b.hi) : b.hi);
    }
    return search;
  }
  [[nodiscard]] const std::vector<RobotParameter>& free() const { return free_; }
  [[nodiscard]] double window() const { return robot_.settling.window; }

 private:
  RobotModel robot_;
  std::vector<FamilyBox> box_;
  std::vector<RobotParameter> free_;
  std::vector<const Candidate*> profiles_;
  std::vector<CommandSamples> samples_;
};

// An objective the settling model cannot evaluate there (a repeated eigenvalue).
template <class F>
double guarded(F&& f) {
  try {
    return f();
  } catch (const InputError&) {
    return kUnevaluated;
  }
}

CalibrationData table6_data(const std::vector<const Candidate*>& profiles) {
  CalibrationData data;
  for (const Candidate* c : profiles) {
    CalibrationRun run;
    run.name = c->name;
    run.profile = c->profile;
    run.end_of_move = c->profile.duration();
    run.settling_time = c->paper_settling;
    run.settling_time_std = kTable6SettlingStd;
    data.runs.push_back(std::move(run));
  }
  return data;
}

}  // namespace

FamilyCalibration calibrate_family(const StudySpec& spec, const std::string& name,
                                   const std::vector<FamilyBox>& box,
                                   const std::vector<const Candidate*>& profiles, std::size_t cubic,
                                   std::size_t quintic, const FamilyCalibration* simpler) {
  const FamilyModel family(spec, box, profiles);
  // A richer family holds the simpler one (its extra numbers at their neutral values): the simpler
  // family's findings seed its searches, so that it never finds worse.
  const auto seeded = [&](const std::vector<double>& point) {
    std::vector<std::vector<double>> seeds;
    if (!simpler) return seeds;
    std::vector<double> x = point;
    for (std::size_t i = point.size(); i < box.size(); ++i)
      x.push_back(box[i].log ? std::log10(box[i].neutral) : box[i].neutral);
    seeds.push_back(x);
    return seeds;
  };
  const int generations =
      std::max(kFewestGenerations, int(std::lround(kSearchGenerationShare * spec.optimizer.generations)));
  const OptimizerOptions o{.population = kSearchPopulation,
                           .generations = generations,
                           .seed = spec.optimizer.seed,
                           .threads = spec.optimizer.threads};
  FamilyCalibration out{.name = name, .box = box};
  // The best fit: a global search of Table 6's misfit over the box, then the calibration from there
  // (its local fit, intervals and identifiability).
  const SearchResult fit = population_search(family.problem([&](const std::vector<double>& x) {
    return guarded([&] {
      const std::vector<double> t = family.settling_at(x);
      double misfit = 0.0;
      for (std::size_t i = 0; i < t.size(); ++i)
        misfit += std::pow((t[i] - *profiles[i]->paper_settling) / kTable6SettlingStd, 2);
      return misfit;
    });
  }),
                                             o, seeded(simpler ? simpler->fit_point : std::vector<double>{}));
  out.fit_point = fit.x;
  out.fit = calibrate(family.robot_at(fit.x), family.free(), table6_data(profiles),
                      {.starts = kFitStarts, .seed = spec.optimizer.seed, .threads = spec.optimizer.threads});
  // The ordering: the quintic's settling less the cubic's, the cubic held at the paper's.
  const double anchor = *profiles[cubic]->paper_settling;
  const SearchResult gap = population_search(family.problem([&](const std::vector<double>& x) {
    return guarded([&] {
      const std::vector<double> t = family.settling_at(x);
      const double off = std::max(0.0, std::abs(t[cubic] - anchor) - kCubicTolerance);
      return t[quintic] - t[cubic] + kAnchorPenalty * off;
    });
  }),
                                             o, seeded(simpler ? simpler->gap_point : std::vector<double>{}));
  out.gap_point = gap.x;
  out.evaluations = fit.evaluations + gap.evaluations;
  out.best_robot = family.robot_at(gap.x);
  const SettlingModel best(out.best_robot);
  for (const Candidate* c : profiles) out.best_settling.push_back(best.predict(c->profile).settling_time);
  const auto& tc = out.best_settling[cubic];
  const auto& tq = out.best_settling[quintic];
  out.best_gap = tc && tq ? *tq - *tc : INFINITY;
  out.reproduces = out.best_gap < 0.0 && std::abs(*tc - anchor) <= kCubicTolerance;
  out.cubic_tolerance = kCubicTolerance;
  return out;
}

std::optional<CalibrationStudy> study_calibration(const StudySpec& spec, const std::vector<MoveStudy>& moves,
                                                  const StudyProgress& progress) {
  for (const MoveStudy& m : moves) {
    CalibrationStudy s;
    for (const Candidate& c : m.candidates) {
      if (c.paper_settling) s.profiles.push_back(&c);
    }
    const auto index = [&](int degree) {
      const Candidate* c = find(m, {Role::kPublished, degree});
      return std::size_t(std::find(s.profiles.begin(), s.profiles.end(), c) - s.profiles.begin());
    };
    const std::size_t cubic = index(3), quintic = index(5);
    if (cubic >= s.profiles.size() || quintic >= s.profiles.size()) continue;
    s.cubic = cubic;
    s.quintic = quintic;
    for (const auto& [name, box] : families()) {
      progress("calibration: " + name + " to Table 6");
      // Each family holds the first (the built-in family), whose findings seed its searches.
      const FamilyCalibration* simpler = s.families.empty() ? nullptr : &s.families.front();
      s.families.push_back(calibrate_family(spec, name, box, s.profiles, cubic, quintic, simpler));
    }
    return s;
  }
  return std::nullopt;
}

}  // namespace takt::study
