#include "takt/study/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "paper_reference.hpp"
#include "takt/design/design_run.hpp"
#include "takt/design/nsga2_design.hpp"
#include "takt/design/paper_asymmetric.hpp"
#include "takt/design/quintic_jerk_experiment.hpp"
#include "takt/design/response_surface.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/error.hpp"
#include "takt/ilc/learning_control.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/metrics/rotary_acceleration.hpp"
#include "takt/physics/slip.hpp"
#include "takt/profile/sampling.hpp"
#include "takt/profile/scurve.hpp"
#include "takt/profile/shaped_profile.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"
#include "takt/sim/settling_model.hpp"
#include "takt/sim/simulation.hpp"
#include "takt/sim/spectrum.hpp"

namespace takt {
namespace {

using Json = nlohmann::ordered_json;
using Style = FigureSeries::Style;

// What the study reads off every simulation.
constexpr double kWideBand[2] = {11.5, 12.5};    // Hz, the paper's Riemann sum (§3.3)
constexpr double kNarrowBand[2] = {11.9, 12.1};  // Hz, Table 7
constexpr double kSpectrumResolution = 0.01;     // Hz, zero padding of the spectra
constexpr double kInputRate = 1000.0;            // Hz, sampling of the input profiles' spectra
constexpr double kPlotRate = 500.0;              // Hz, sampling of the profile figures
constexpr double kRotarySampleRate = 100000.0;   // Hz, peak √(α²+ω⁴) of a non-Bezier rotation
constexpr double kSlipTolerance = 1e-6;          // relative: a design on its limit meets it
constexpr double kWaferSlipTolerance = 1e-3;     // [mm]: less than this on the end effector is no slip

std::string degree_name(int degree) {
  switch (degree) {
    case 3:
      return "cubic";
    case 5:
      return "quintic";
    case 7:
      return "septic";
    default:
      return "degree-" + std::to_string(degree);
  }
}

std::string ratios_text(std::span<const double> ratios) {
  std::string out;
  for (double r : ratios) out.append(out.empty() ? "" : " ").append(format_significant(r, 4));
  return out;
}

double percent_difference(double value, double reference) {
  return 100.0 * (value - reference) / reference;
}

// One profile the study compares.
struct Candidate {
  std::string name;
  std::string origin;  // "paper", "design", "comparator"
  Profile profile;
  ProfileMetrics metrics;
  double peak_slip_acceleration = 0.0;  // linear: max(acc, dec) share; rotation: max √(α²+ω⁴)
  double slip_factor = 0.0;             // how far under the real thresholds (the achieved safety factor)
  std::optional<double> paper_settling;
  SimulationResult sim;
  Spectrum residual_spectrum;
  double residual_wide = 0.0, residual_narrow = 0.0, input_narrow = 0.0;
  bool eligible = false;
  std::string verdict;
};

// A move's thresholds: the paper's symmetric design limit (Eq 6), the real thresholds (no safety
// factor) and the limits with it, in the move's unit.
struct MoveLimits {
  SlipLimits design;
  SlipLimits real;
  SlipLimits safe;
  double radius = 1.0;
};

struct MoveStudy {
  const StudyMove* move = nullptr;
  MoveLimits limits;
  RobotModel robot;
  std::vector<Candidate> candidates;
  std::vector<std::pair<int, DesignResult>> designs;  // symmetric, by degree
  std::vector<std::pair<std::string, DesignResult>> asymmetric_fronts;
  std::vector<std::pair<std::string, IlcRun>> ilc;
  std::vector<std::pair<std::string, SimulationResult>> ilc_sims;
  std::optional<std::size_t> recommended;
};

MoveLimits move_limits(const StudySpec& spec, const StudyMove& move) {
  const StudyWafer& w = spec.wafer;
  MoveLimits l;
  const SlipLimits friction = friction_slip_limits(w.friction_coefficient, w.safety_factor);
  if (move.rotary()) {
    // The paper's rotation: the friction limit at the wafer centre, over the radius (tilt is the
    // linear arm's droop and does not enter).
    l.radius = *move.radius;
    l.design = {friction.acceleration / l.radius, friction.deceleration / l.radius};
    l.safe = l.design;
    const SlipLimits real = friction_slip_limits(w.friction_coefficient, 1.0);
    l.real = {real.acceleration, real.deceleration};
  } else {
    l.design = friction;
    TiltSlipModel tilt{.friction_coefficient = w.friction_coefficient,
                       .tilt_accel_deg = w.tilt_accel_deg,
                       .tilt_decel_deg = w.tilt_decel_deg,
                       .wafer_mass = w.mass,
                       .drag = w.drag,
                       .safety_factor = 1.0};
    l.real = tilt_slip_limits(tilt);
    tilt.safety_factor = w.safety_factor;
    l.safe = tilt_slip_limits(tilt);
  }
  return l;
}

// The robot as the move sees it. A rotation's tip deflects with the wafer centre's tangential
// acceleration r·α, so the modes' gain (per mm/s²) becomes per rad/s²; its wafer is not simulated
// (its slip is checked on √(α²+ω⁴)·r instead).
RobotModel move_robot(const StudySpec& spec, const StudyMove& move) {
  RobotModel robot = spec.robot;
  if (move.rotary()) {
    for (ArmMode& m : robot.modes) m.gain *= *move.radius;
    robot.wafer.reset();
  } else {
    const StudyWafer& w = spec.wafer;
    robot.wafer = WaferModel{w.friction_coefficient, w.mass, w.tilt_accel_deg, w.tilt_decel_deg, w.drag};
  }
  return robot;
}

void add_candidate(MoveStudy& m, std::string name, std::string origin, Profile profile,
                   std::optional<double> paper_settling = std::nullopt) {
  Candidate c{.name = std::move(name), .origin = std::move(origin), .profile = std::move(profile)};
  c.metrics = compute_metrics(c.profile);
  if (m.move->rotary()) {
    c.peak_slip_acceleration = profile_peak_rotary_acceleration(c.profile, kRotarySampleRate);
    c.slip_factor = m.limits.real.acceleration / (c.peak_slip_acceleration * m.limits.radius);
  } else {
    c.slip_factor = std::min(m.limits.real.acceleration / c.metrics.peak_acceleration,
                             m.limits.real.deceleration / c.metrics.peak_deceleration);
  }
  c.paper_settling = paper_settling;
  m.candidates.push_back(std::move(c));
}

const Candidate* find(const MoveStudy& m, const std::string& name) {
  for (const auto& c : m.candidates) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

BezierProfile published_profile(double distance, const paper::PublishedProfile& p) {
  std::optional<RampShape> decel;
  if (p.decel_degree) decel = RampShape{p.decel_degree, p.decel_time, p.decel_ratios};
  return BezierProfile(distance, p.velocity, RampShape{p.accel_degree, p.accel_time, p.accel_ratios}, decel);
}

const std::vector<paper::PublishedProfile>* published(const StudyMove& move) {
  if (move.paper == PaperMove::kLinear) return &paper::linear_profiles();
  if (move.paper == PaperMove::kRotation) return &paper::rotation_profiles();
  return nullptr;
}

// The figures' groups: the paper's profiles with their S-curves, and takt's; one group without the paper.
std::vector<std::pair<std::string, std::vector<const Candidate*>>> figure_groups(const MoveStudy& m) {
  std::vector<const Candidate*> paper, takt;
  for (const auto& c : m.candidates) {
    const bool papers = c.origin == "paper" || c.name.rfind("S-curve (paper", 0) == 0;
    (papers ? paper : takt).push_back(&c);
  }
  if (paper.empty()) return {{"", takt}};
  return {{"paper", paper}, {"takt", takt}};
}

std::string group_title(const std::string& group) {
  if (group == "paper") return " (the paper's profiles and S-curves)";
  if (group == "takt") return " (takt's designs and comparators)";
  return "";
}

// ---- Step 1: designs beside the paper's Table 5 ----------------------------------------------------

DesignLimits design_limits(const StudyMove& move, const SlipLimits& slip) {
  return {move.distance,     move.max_velocity, move.motor_time_constant,
          slip.acceleration, slip.deceleration, move.rotary()};
}

void run_designs(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  const StudyMove& move = *m.move;
  if (const auto* profiles = published(move)) {
    for (const auto& p : *profiles) {
      add_candidate(m, std::string(p.name), "paper", Profile(published_profile(move.distance, p)),
                    p.measured_settling);
    }
  }
  for (int degree : move.degrees) {
    progress("design " + move.name + ": " + degree_name(degree) + " Bezier (NSGA-II)");
    const BezierDesignProblem problem(design_limits(move, m.limits.design), default_ramp_bounds(degree),
                                      std::nullopt);
    DesignResult result = design_nsga2(problem, spec.optimizer);
    add_candidate(m, degree_name(degree) + " design", "design",
                  Profile(problem.profile(result.front[result.knee].x)));
    m.designs.emplace_back(degree, std::move(result));
  }
}

ReportTable design_table(const MoveStudy& m) {
  const StudyMove& move = *m.move;
  ReportTable t{.id = "design-" + move.name,
                .title = "Knees of the designed Pareto fronts beside the paper's Table 5 (" + move.name +
                         ", " + move.unit() + ")",
                .note = "Designed under the friction limit of Eq 6 (" +
                        format_significant(m.limits.design.acceleration, 5) + " " + move.unit() +
                        "/s²), peak acceleration computed exactly. Paper rows: the published parameters "
                        "evaluated exactly; printed_travel_time is what the paper prints, and "
                        "design_vs_printed_percent how far the "
                        "design's travel time is from it."};
  t.columns = {"profile",
               "accel_time",
               "velocity",
               "ratios",
               "travel_time",
               "peak_jerk",
               "peak_acceleration",
               "acceleration_limit",
               "printed_travel_time",
               "design_vs_printed_percent"};
  for (const auto& [degree, result] : m.designs) {
    const Candidate* knee = find(m, degree_name(degree) + " design");
    const BezierProfile& b = *knee->profile.bezier();
    t.add_row({knee->name, b.accel().time(), b.velocity(), ratios_text(b.accel().ratios()),
               knee->metrics.travel_time, knee->metrics.peak_jerk, knee->metrics.peak_acceleration,
               m.limits.design.acceleration, std::monostate{}, std::monostate{}});
    if (const Candidate* p = find(m, "paper " + degree_name(degree))) {
      const BezierProfile& pb = *p->profile.bezier();
      double printed = 0.0;
      for (const auto& pub : *published(move)) {
        if (pub.name == p->name) printed = pub.printed_travel_time;
      }
      t.add_row({p->name, pb.accel().time(), pb.velocity(), ratios_text(pb.accel().ratios()),
                 p->metrics.travel_time, p->metrics.peak_jerk, p->metrics.peak_acceleration,
                 m.limits.design.acceleration, printed,
                 percent_difference(knee->metrics.travel_time, printed)});
    }
  }
  return t;
}

ReportTable paper_exact_table(const MoveStudy& m) {
  const StudyMove& move = *m.move;
  const bool rotary = move.rotary();
  const double implied = rotary ? paper::kRotationSlipLimit : paper::kLinearSlipLimit;
  ReportTable t{.id = "paper-exact-" + move.name,
                .title = "The paper's profiles evaluated exactly (" + move.name + ")",
                .note = std::string("The paper's own slip limit is ") + format_significant(implied, 4) + " " +
                        move.unit() + "/s². " +
                        (rotary ? "For the rotation the wafer's acceleration includes the centripetal part: "
                                  "peak √(α² + ω⁴). "
                                : "") +
                        "A positive excess: the profile is over the limit it was designed for."};
  t.columns = {"profile",           "printed_travel_time", "exact_travel_time",
               "peak_acceleration", "paper_limit",         "excess_percent"};
  for (const auto& pub : *published(move)) {
    const Candidate* c = find(m, std::string(pub.name));
    const double peak = rotary ? c->peak_slip_acceleration : c->metrics.peak_acceleration;
    t.add_row({c->name, pub.printed_travel_time, c->metrics.travel_time, peak, implied,
               percent_difference(peak, implied)});
  }
  return t;
}

ReportFigure pareto_figure(const MoveStudy& m) {
  const StudyMove& move = *m.move;
  ReportFigure f{.id = "pareto-" + move.name,
                 .title = "Pareto fronts, " + move.name + " move",
                 .caption =
                     "Strict Pareto fronts of travel time against exact peak jerk, their knees, and the "
                     "paper's Table 5 profiles evaluated exactly (" +
                     move.name + ")."};
  f.columns = {"travel_time", "peak_jerk"};
  f.panels = {{.x = 0,
               .y = 1,
               .x_label = "travel time [s]",
               .y_label = "peak jerk [" + move.unit() + "/s^3]",
               .log_y = true}};
  for (const auto& [degree, result] : m.designs) {
    FigureSeries front{.name = degree_name(degree) + " front", .style = Style::kPoints};
    for (const auto& p : result.front) front.points.push_back({p.objectives[0], p.objectives[1]});
    f.series.push_back(std::move(front));
  }
  for (const auto& [name, result] : m.asymmetric_fronts) {
    FigureSeries front{.name = name + " front", .style = Style::kPoints};
    for (const auto& p : result.front) front.points.push_back({p.objectives[0], p.objectives[1]});
    f.series.push_back(std::move(front));
  }
  for (const auto& c : m.candidates) {
    if (c.origin == "comparator") continue;
    f.series.push_back({.name = c.name,
                        .style = Style::kLargePoints,
                        .points = {{c.metrics.travel_time, c.metrics.peak_jerk}}});
  }
  return f;
}

// ---- Beyond the paper: move-and-settle designs, nominal and robust ------------------------------

constexpr double kRobustSpread = 0.2;  // ±20 % of each mode's frequency
constexpr int kRobustPoints = 5;

void run_settle_designs(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  const StudyMove& move = *m.move;
  DesignSpec d;
  d.limits = design_limits(move, m.limits.safe);
  d.accel = default_ramp_bounds(move.degrees.front());
  d.optimizer = spec.optimizer;
  d.objective = DesignSpec::Objective::kMoveAndSettle;
  const std::string degree = degree_name(move.degrees.front());
  progress("design " + move.name + ": " + degree + " Bezier for move-and-settle");
  const DesignRun nominal = run_design(d, "study", {}, &m.robot);
  add_candidate(m, degree + " move-and-settle design", "design", nominal.best_profile);
  d.robust = RobustRange{
      .frequency_lo = 1.0 - kRobustSpread, .frequency_hi = 1.0 + kRobustSpread, .points = kRobustPoints};
  progress("design " + move.name + ": " + degree +
           " Bezier for the worst move-and-settle over ±20 % frequency");
  const DesignRun robust = run_design(d, "study", {}, &m.robot);
  add_candidate(m, degree + " robust move-and-settle design", "design", robust.best_profile);
  progress("design " + move.name + ": time-optimal S-curve for move-and-settle");
  DesignSpec t = d;
  t.robust.reset();
  t.profile = DesignSpec::ProfileKind::kTimeOptimal;
  add_candidate(m, "time-optimal move-and-settle design", "design",
                run_design(t, "study", {}, &m.robot).best_profile);
}

ReportTable settle_table(const MoveStudy& m) {
  ReportTable t{
      .id = "move-and-settle-" + m.move->name,
      .title = "Move-and-settle by the settling model, " + m.move->name +
               " move: nominal and over the mode's frequency ±20 %",
      .note =
          "The settling model (docs/design-spec.md): the convolution of the command with the robot's "
          "servo and modes, noise-free; the simulation table's settling adds the laser noise. The "
          "move-and-settle designs minimise the nominal figure, the robust design the worst over "
          "0.8…1.2 × the frequency. Lower bound: the trapezoid at the slip limits, with no settling."};
  t.columns = {"profile", "travel_time", "settling_time", "move_and_settle", "worst_move_and_settle_20pct"};
  const SettlingObjective worst(
      m.robot,
      RobustRange{
          .frequency_lo = 1.0 - kRobustSpread, .frequency_hi = 1.0 + kRobustSpread, .points = kRobustPoints},
      SettlingObjective::Against::kJerk);
  const SettlingModel nominal(m.robot);
  for (const auto& c : m.candidates) {
    const SettlingPrediction p = nominal.predict(c.profile);
    t.add_row(
        {c.name, p.travel_time, cell(p.settling_time), p.move_and_settle(), worst.score(c.profile).robust});
  }
  const MotionLimits limits{.velocity = m.move->max_velocity,
                            .acceleration = m.limits.safe.acceleration,
                            .deceleration = m.limits.safe.deceleration};
  const double bound = trapezoid_profile(m.move->distance, limits).duration();
  t.add_row({"lower bound: trapezoid at the slip limits", bound, 0.0, bound, bound});
  return t;
}

ReportFigure sensitivity_figure(const MoveStudy& m) {
  ReportFigure f{
      .id = "sensitivity-" + m.move->name,
      .title = "Settling time against the mode's frequency, " + m.move->name + " move",
      .caption =
          "The settling model's settling time (the envelope's beyond the window) with every mode's "
          "frequency scaled: how each profile copes with an arm whose mode drifts."};
  f.columns = {"frequency_multiple", "settling_time"};
  f.panels = {{.x = 0,
               .y = 1,
               .x_label = "mode frequency / nominal",
               .y_label = "settling time [s]",
               .reference_lines = {m.robot.settling.window}}};
  for (const auto& c : m.candidates) {
    if (c.origin == "paper" || c.name.rfind("S-curve", 0) == 0) continue;
    FigureSeries s{.name = c.name, .style = Style::kLines};
    for (const SensitivityPoint& p : settling_sensitivity(c.profile, m.robot, 0.6, 1.4, 41))
      s.points.push_back({p.multiple, p.prediction.settling_time.value_or(p.prediction.envelope_settling)});
    f.series.push_back(std::move(s));
  }
  return f;
}

// ---- Step 2: comparators -----------------------------------------------------------------------

void add_comparators(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  const StudyMove& move = *m.move;
  progress("comparators " + move.name + ": matched S-curves, time-optimal, " +
           std::string(to_string(spec.shaper)) + "-shaped");
  // The paper matches its S-curves to its own Bezier profiles; without them, to the designs. Copies:
  // adding a candidate moves the others.
  std::vector<std::pair<std::string, BezierProfile>> bases;
  for (int degree : move.degrees) {
    const std::string base =
        (published(move) ? "paper " : "") + degree_name(degree) + (published(move) ? "" : " design");
    if (const Candidate* c = find(m, base)) bases.emplace_back(base, *c->profile.bezier());
  }
  for (const auto& [base, b] : bases) {
    const double ramp = b.duration() - move.distance / b.velocity();
    std::optional<double> settling;
    if (move.paper == PaperMove::kLinear && base == "paper cubic") settling = paper::kScurveCubicSettling;
    if (move.paper == PaperMove::kLinear && base == "paper quintic") settling = paper::kScurveQuinticSettling;
    add_candidate(m, "S-curve (" + base + ")", "comparator",
                  Profile(ProfileKind::kSCurve,
                          scurve_profile(move.distance, b.velocity(), {ramp, spec.scurve_jerk_fraction})),
                  settling);
  }
  // The time-optimal S-curve under the same slip limits, with the jerk of the first design's knee.
  const double jerk = find(m, degree_name(move.degrees.front()) + " design")->metrics.peak_jerk;
  MotionLimits limits{.velocity = move.max_velocity,
                      .acceleration = m.limits.safe.acceleration,
                      .deceleration = m.limits.safe.deceleration,
                      .jerk = jerk,
                      .decel_jerk = jerk};
  const Profile optimal(ProfileKind::kTimeOptimal, time_optimal_profile(move.distance, limits));
  add_candidate(m, "time-optimal", "comparator", optimal);
  const ArmMode& mode = m.robot.modes.front();
  const InputShaper shaper{.kind = spec.shaper, .frequency = mode.frequency, .damping = mode.damping};
  std::string shaped_name = std::string(to_string(spec.shaper));
  std::transform(shaped_name.begin(), shaped_name.end(), shaped_name.begin(), ::toupper);
  add_candidate(m, "time-optimal + " + shaped_name, "comparator",
                Profile(ShapedProfile(std::make_shared<const Profile>(optimal), shaper)));
}

ReportTable profiles_table(const StudySpec& spec, const MoveStudy& m) {
  const StudyMove& move = *m.move;
  ReportTable t{
      .id = "profiles-" + move.name,
      .title = "Every profile of the " + move.name + " move: exact figures (" + move.unit() + ", s)",
      .note = std::string("slip_factor: the real slip threshold over the profile's peak (") +
              (move.rotary() ? "√(α² + ω⁴)·r against μs·g"
                             : "acceleration against a_s1, deceleration against a_s2 of Eq 12–13") +
              "), i.e. the safety factor the profile keeps; the study asks for " +
              format_significant(spec.wafer.safety_factor, 4) + "."};
  t.columns = {"profile",           "origin",        "kind",
               "travel_time",       "peak_velocity", "peak_acceleration",
               "peak_deceleration", "peak_jerk",     "slip_factor"};
  for (const auto& c : m.candidates) {
    t.add_row({c.name, c.origin,
               std::string(to_string(c.profile.kind())) + (c.profile.shaped() ? " (shaped)" : ""),
               c.metrics.travel_time, c.metrics.peak_velocity, c.metrics.peak_acceleration,
               c.metrics.peak_deceleration, cell(c.metrics.peak_jerk), c.slip_factor});
  }
  return t;
}

ReportFigure profiles_figure(const MoveStudy& m, const std::string& group,
                             const std::vector<const Candidate*>& candidates) {
  const StudyMove& move = *m.move;
  const std::string u = move.unit();
  ReportFigure f{.id = "profiles-" + move.name + (group.empty() ? "" : "-" + group),
                 .title = "Velocity, acceleration and jerk, " + move.name + " move" + group_title(group),
                 .caption = "The profiles of the " + move.name + " move" + group_title(group) +
                            ", sampled at " + format_significant(kPlotRate, 3) + " Hz."};
  f.columns = {"time", "velocity", "acceleration", "jerk"};
  f.panels = {{.x = 0, .y = 1, .x_label = "time [s]", .y_label = "velocity [" + u + "/s]"},
              {.x = 0, .y = 2, .x_label = "time [s]", .y_label = "acceleration [" + u + "/s^2]"},
              {.x = 0, .y = 3, .x_label = "time [s]", .y_label = "jerk [" + u + "/s^3]"}};
  for (const Candidate* c : candidates) {
    FigureSeries s{.name = c->name, .style = Style::kLines};
    for (const Sample& p : sample(c->profile, kPlotRate))
      s.points.push_back({p.time, p.state.velocity, p.state.acceleration, p.state.jerk});
    f.series.push_back(std::move(s));
  }
  return f;
}

// ---- Step 3: slip thresholds and the asymmetric design ------------------------------------------

void run_asymmetric(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  const StudyMove& move = *m.move;
  if (!move.asymmetric) return;
  const auto [accel_degree, decel_degree] = *move.asymmetric;
  const std::string pair = degree_name(accel_degree) + "-" + degree_name(decel_degree);
  const BezierDesignProblem problem(design_limits(move, m.limits.safe), default_ramp_bounds(accel_degree),
                                    default_ramp_bounds(decel_degree));
  progress("design " + move.name + ": " + pair + " Bezier, the paper's method");
  const PaperAsymmetricDesign paper_way = design_paper_asymmetric(problem, spec.optimizer);
  add_candidate(m, pair + " design (paper's method)", "design", Profile(problem.profile(paper_way.x)));
  progress("design " + move.name + ": " + pair + " Bezier, joint optimization");
  DesignResult joint = design_nsga2(problem, spec.optimizer);
  add_candidate(m, pair + " design (joint)", "design", Profile(problem.profile(joint.front[joint.knee].x)));
  m.asymmetric_fronts.emplace_back(pair + " joint", std::move(joint));
}

ReportTable slip_table(const StudySpec& spec, const std::vector<MoveStudy>& moves) {
  const StudyWafer& w = spec.wafer;
  ReportTable t{
      .id = "slip-thresholds",
      .title = "Slip thresholds: Eq 6 and the tilted end effector of Eq 12–13 (Table 8)",
      .note = "μs = " + format_significant(w.friction_coefficient, 4) + ", SF = " +
              format_significant(w.safety_factor, 4) + ", θ1 = " + format_significant(w.tilt_accel_deg, 4) +
              "°, θ2 = " + format_significant(w.tilt_decel_deg, 4) +
              "°, m = " + format_significant(w.mass, 4) + " kg, F_D = " + format_significant(w.drag, 4) +
              " N. The paper's figures: its results imply 1709 mm/s² and 2.591 rad/s²; §4.1 puts the "
              "decelerating threshold about 20 mm/s² below the accelerating one."};
  t.columns = {"quantity", "unit", "takt", "paper", "difference_percent"};
  const SlipLimits friction = friction_slip_limits(w.friction_coefficient, w.safety_factor);
  t.add_row({"μs·g/SF (Eq 6)", "mm/s²", friction.acceleration, paper::kLinearSlipLimit,
             percent_difference(friction.acceleration, paper::kLinearSlipLimit)});
  for (const MoveStudy& m : moves) {
    if (m.move->rotary()) {
      std::optional<double> p;
      if (m.move->paper == PaperMove::kRotation) p = paper::kRotationSlipLimit;
      t.add_row({"μs·g/(SF·r), " + m.move->name, "rad/s²", m.limits.safe.acceleration, cell(p),
                 p ? TableCell(percent_difference(m.limits.safe.acceleration, *p)) : TableCell{}});
    }
  }
  for (const MoveStudy& m : moves) {
    if (m.move->rotary()) continue;
    t.add_row({"a_s1 accelerating (Eq 12), no SF", "mm/s²", m.limits.real.acceleration, std::monostate{},
               std::monostate{}});
    t.add_row({"a_s2 decelerating (Eq 13), no SF", "mm/s²", m.limits.real.deceleration, std::monostate{},
               std::monostate{}});
    t.add_row({"a_s1 − a_s2", "mm/s²", m.limits.real.acceleration - m.limits.real.deceleration,
               paper::kTiltThresholdDrop,
               percent_difference(m.limits.real.acceleration - m.limits.real.deceleration,
                                  paper::kTiltThresholdDrop)});
    t.add_row({"a_s1/SF (accel limit of the asymmetric design)", "mm/s²", m.limits.safe.acceleration,
               std::monostate{}, std::monostate{}});
    t.add_row({"a_s2/SF (decel limit of the asymmetric design)", "mm/s²", m.limits.safe.deceleration,
               std::monostate{}, std::monostate{}});
    break;  // the thresholds are the move's wafer's, the same for every linear move
  }
  return t;
}

ReportTable asymmetric_table(const MoveStudy& m) {
  const StudyMove& move = *m.move;
  ReportTable t{
      .id = "asymmetric-" + move.name,
      .title = "Asymmetric designs beside the paper's Table 9 (" + move.name + ")",
      .note = "Limits: acceleration " + format_significant(m.limits.safe.acceleration, 6) +
              ", deceleration " + format_significant(m.limits.safe.deceleration, 6) + " " + move.unit() +
              "/s² (the tilt thresholds over SF). The paper's method keeps the accel design's knee and "
              "takes the decel ramp from the decel degree's front at the same velocity; joint "
              "optimization designs both ramps together."};
  t.columns = {"profile",           "accel_time",   "velocity",           "accel_ratios",
               "decel_time",        "decel_ratios", "travel_time",        "peak_acceleration",
               "peak_deceleration", "peak_jerk",    "printed_travel_time"};
  for (const auto& c : m.candidates) {
    const BezierProfile* b = c.profile.bezier();
    if (!b || b->symmetric()) continue;
    std::optional<double> printed;
    if (c.origin == "paper") {
      for (const auto& pub : *published(move)) {
        if (pub.name == c.name) printed = pub.printed_travel_time;
      }
    }
    t.add_row({c.name, b->accel().time(), b->velocity(), ratios_text(b->accel().ratios()), b->decel().time(),
               ratios_text(b->decel().ratios()), c.metrics.travel_time, c.metrics.peak_acceleration,
               c.metrics.peak_deceleration, c.metrics.peak_jerk, cell(printed)});
  }
  return t;
}

// ---- Step 4: simulation -------------------------------------------------------------------------

// What the laser reads after the move in each noisy repeat: the records the paper windows and
// concatenates (§3.3).
std::vector<std::vector<double>> measured_records(const SimulationResult& sim, const RobotModel& robot) {
  std::vector<std::vector<double>> records(std::size_t(std::max(1, robot.settling.repeats)));
  for (std::size_t r = 0; r < records.size(); ++r) {
    for (std::size_t k = 0; k < sim.timeseries.size(); ++k) {
      if (sim.timeseries[k].t < sim.travel_time) continue;
      records[r].push_back(sim.timeseries[k].tip +
                           robot.sensor_noise * laser_noise(robot.settling.seed, int(r), (long long)k));
    }
  }
  return records;
}

void simulate_all(MoveStudy& m, const StudyProgress& progress) {
  progress("simulate " + m.move->name + ": " + std::to_string(m.candidates.size()) + " profiles × " +
           std::to_string(m.robot.settling.repeats) + " noisy repeats");
  for (Candidate& c : m.candidates) {
    c.sim = simulate(c.profile, m.robot, true);
    c.residual_spectrum = energy_spectrum(measured_records(c.sim, m.robot), m.robot.rate,
                                          {.hann = true, .resolution = kSpectrumResolution});
    c.residual_wide = band_energy(c.residual_spectrum, kWideBand[0], kWideBand[1]);
    c.residual_narrow = band_energy(c.residual_spectrum, kNarrowBand[0], kNarrowBand[1]);
    std::vector<double> velocity;
    for (const Sample& s : sample(c.profile, kInputRate)) velocity.push_back(s.state.velocity);
    const Spectrum input =
        energy_spectrum({velocity}, kInputRate, {.hann = false, .resolution = kSpectrumResolution});
    c.input_narrow = band_energy(input, kNarrowBand[0], kNarrowBand[1]);
  }
}

void recommend(const StudySpec& spec, MoveStudy& m) {
  const double required = spec.wafer.safety_factor * (1.0 - kSlipTolerance);
  for (std::size_t i = 0; i < m.candidates.size(); ++i) {
    Candidate& c = m.candidates[i];
    if (c.slip_factor < required) {
      c.verdict = "slip factor " + format_significant(c.slip_factor, 4) + " < " +
                  format_significant(spec.wafer.safety_factor, 4);
    } else if (c.sim.wafer_slip > kWaferSlipTolerance) {
      c.verdict = "the simulated wafer slips " + format_significant(c.sim.wafer_slip, 3) + " mm";
    } else if (!c.sim.settling_time) {
      c.verdict = "does not settle within the window";
    } else {
      c.eligible = true;
      c.verdict = "eligible";
      if (!m.recommended || *c.sim.move_and_settle() < *m.candidates[*m.recommended].sim.move_and_settle())
        m.recommended = i;
    }
  }
  if (m.recommended) m.candidates[*m.recommended].verdict = "recommended";
}

ReportTable simulation_table(const MoveStudy& m) {
  const StudyMove& move = *m.move;
  ReportTable t{
      .id = "simulation-" + move.name,
      .title = "Simulation of every profile, " + move.name +
               " move (Table 6 beside the paper's measured "
               "settling times; Table 7's bands of the residual vibration)",
      .note = "settling_time: mean over " + std::to_string(m.robot.settling.repeats) +
              " noisy repeats of the time after the move until the tip stays within ±" +
              format_significant(m.robot.settling.band * 1000.0, 3) +
              " µm; empty when a repeat does "
              "not settle within the " +
              format_significant(m.robot.settling.window, 3) +
              " s window. Energies: the laser's reading over the window in each repeat, Hann-windowed, "
              "concatenated (as the paper, §3.3), |X|² [mm²·s²] summed over the band." +
              (move.rotary() ? " The rotation's wafer is not simulated." : "")};
  t.columns = {"profile",          "travel_time",         "settling_time",
               "move_and_settle",  "paper_settling_time", "settling_difference",
               "residual_peak_mm", "max_tracking_error",  "wafer_slip_mm",
               "energy_11.5_12.5", "energy_11.9_12.1",    "slip_factor",
               "verdict"};
  for (const auto& c : m.candidates) {
    const auto diff = c.sim.settling_time && c.paper_settling
                          ? std::optional<double>(*c.sim.settling_time - *c.paper_settling)
                          : std::nullopt;
    t.add_row({c.name, c.metrics.travel_time, cell(c.sim.settling_time), cell(c.sim.move_and_settle()),
               cell(c.paper_settling), cell(diff), c.sim.residual_peak, c.sim.max_tracking_error,
               move.rotary() ? TableCell{} : TableCell(c.sim.wafer_slip), c.residual_wide, c.residual_narrow,
               c.slip_factor, c.verdict});
  }
  return t;
}

ReportTable band_energy_table(const std::vector<MoveStudy>& moves) {
  ReportTable t{
      .id = "band-energy",
      .title = "Table 7: energy of the input profiles in 11.9–12.1 Hz, Bezier against its S-curve",
      .note = "Energy of the commanded velocity's spectrum (|X|², " + format_significant(kInputRate, 3) +
              " Hz, zero-padded to 0.01 Hz). The paper's unit (J) and scaling are not stated, so the "
              "comparable figure is the ratio Bezier / S-curve."};
  t.columns = {"move",  "degree",       "bezier",        "s_curve",
               "ratio", "paper_bezier", "paper_s_curve", "paper_ratio"};
  for (const MoveStudy& m : moves) {
    if (!published(*m.move)) continue;
    for (const auto& row : paper::kTable7) {
      if (row.move != to_string(m.move->paper)) continue;
      const Candidate* b = find(m, "paper " + degree_name(row.degree));
      const Candidate* s = find(m, "S-curve (paper " + degree_name(row.degree) + ")");
      if (!b || !s) continue;
      t.add_row({m.move->name, double(row.degree), b->input_narrow, s->input_narrow,
                 b->input_narrow / s->input_narrow, row.bezier, row.comparison, row.bezier / row.comparison});
    }
  }
  return t;
}

ReportFigure residual_figure(const MoveStudy& m, bool with_ilc, const std::string& group = {},
                             const std::vector<const Candidate*>& candidates = {}) {
  const StudyMove& move = *m.move;
  ReportFigure f{.id = std::string(with_ilc ? "ilc-residual-" : "residual-") + move.name +
                       (group.empty() ? "" : "-" + group),
                 .title = std::string(with_ilc ? "Residual vibration with ILC, " : "Residual vibration, ") +
                          move.name + " move" + group_title(group),
                 .caption = "Tip displacement after the end of the commanded move (noise-free), with the ±" +
                            format_significant(m.robot.settling.band * 1000.0, 3) + " µm settling band" +
                            (with_ilc ? ", after the last ILC iteration (Fig 11)." : ".")};
  f.columns = {"time_after_move", "tip"};
  f.panels = {{.x = 0,
               .y = 1,
               .x_label = "time after the move [s]",
               .y_label = "tip displacement [mm]",
               .reference_lines = {m.robot.settling.band, -m.robot.settling.band},
               .x_range = std::pair{0.0, m.robot.settling.window}}};
  const auto add = [&](const std::string& name, const SimulationResult& sim, Style style) {
    FigureSeries s{.name = name, .style = style};
    const std::size_t step = std::max<std::size_t>(1, std::size_t(std::lround(m.robot.rate / 2000.0)));
    std::size_t k = 0;
    for (const auto& p : sim.timeseries) {
      if (p.t >= sim.travel_time && k++ % step == 0) s.points.push_back({p.t - sim.travel_time, p.tip});
    }
    f.series.push_back(std::move(s));
  };
  if (with_ilc) {
    for (const auto& [name, sim] : m.ilc_sims) add(name + " + ILC", sim, Style::kLines);
  } else {
    for (const Candidate* c : candidates) add(c->name, c->sim, Style::kLines);
  }
  return f;
}

ReportFigure spectrum_figure(const MoveStudy& m) {
  const StudyMove& move = *m.move;
  const double f0 = m.robot.modes.front().frequency;
  ReportFigure f{.id = "spectrum-" + move.name,
                 .title = "Energy spectra of the residual vibration, " + move.name + " move",
                 .caption =
                     "|X(f)|² of the laser's reading over the window after the move, each repeat "
                     "Hann-windowed and the repeats concatenated as in the paper (whose 2 Hz side lines, "
                     "from the 0.5 s records, show here too), around the arm's " +
                     format_significant(f0, 3) + " Hz mode (Fig 5, 7)."};
  f.columns = {"frequency", "energy"};
  f.panels = {{.x = 0,
               .y = 1,
               .x_label = "frequency [Hz]",
               .y_label = "energy [mm^2 s^2]",
               .log_y = true,
               .x_range = std::pair{std::max(0.0, f0 - 4.0), f0 + 4.0}}};
  for (const auto& c : m.candidates) {
    FigureSeries s{.name = c.name, .style = c.origin == "paper" ? Style::kDashed : Style::kLines};
    const Spectrum& sp = c.residual_spectrum;
    for (std::size_t k = 0; k < sp.frequency.size(); ++k) {
      if (sp.frequency[k] >= f0 - 4.0 && sp.frequency[k] <= f0 + 4.0 && sp.energy[k] > 0.0)
        s.points.push_back({sp.frequency[k], sp.energy[k]});
    }
    f.series.push_back(std::move(s));
  }
  return f;
}

// ---- Step 5: ILC --------------------------------------------------------------------------------

void run_learning(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  std::vector<std::string> names;
  for (const auto& c : m.candidates) {
    const BezierProfile* b = c.profile.bezier();
    if (!b) continue;
    const bool wanted = published(*m.move) ? c.origin == "paper" : c.origin == "design";
    if (wanted && (b->accel().degree() <= 5 && b->decel().degree() <= 5)) names.push_back(c.name);
  }
  for (const auto& name : names) {
    progress("ilc " + m.move->name + ": " + name + ", " + std::to_string(spec.ilc.iterations) +
             " iterations");
    const Candidate& c = *find(m, name);
    IlcRun run = run_ilc(c.profile, m.robot, spec.ilc);
    m.ilc_sims.emplace_back(name, simulate_command(run.input, c.metrics.travel_time, m.robot, true));
    m.ilc.emplace_back(name, std::move(run));
  }
}

ReportTable ilc_table(const StudySpec& spec, const MoveStudy& m) {
  ReportTable t{.id = "ilc-" + m.move->name,
                .title = "Iterative learning control, " + m.move->name + " move (Fig 10–12)",
                .note = "Gain " + format_significant(spec.ilc.gain, 3) + ", Q-filter cut-off " +
                        format_significant(spec.ilc.cutoff, 3) +
                        " Hz; iteration 0 is the plain profile. Errors: "
                        "reference − encoder over the move and the window."};
  t.columns = {"profile", "iteration", "rms_error", "max_error", "settling_time", "status"};
  for (const auto& [name, run] : m.ilc) {
    for (std::size_t k = 0; k < run.iterations.size(); ++k) {
      const IlcIteration& it = run.iterations[k];
      t.add_row({name, double(k), it.rms_error, it.max_error, cell(it.settling_time),
                 k + 1 == run.iterations.size() ? run.status : std::string()});
    }
  }
  return t;
}

ReportFigure ilc_figure(const MoveStudy& m) {
  ReportFigure f{.id = "ilc-" + m.move->name,
                 .title = "Tracking error per ILC iteration, " + m.move->name + " move",
                 .caption = "RMS of reference − encoder per iteration (Fig 10)."};
  f.columns = {"iteration", "rms_error"};
  f.panels = {{.x = 0,
               .y = 1,
               .x_label = "iteration",
               .y_label = "rms tracking error [" + m.move->unit() + "]",
               .log_y = true}};
  for (const auto& [name, run] : m.ilc) {
    FigureSeries s{.name = name, .style = Style::kLinesPoints};
    for (std::size_t k = 0; k < run.iterations.size(); ++k)
      s.points.push_back({double(k), run.iterations[k].rms_error});
    f.series.push_back(std::move(s));
  }
  return f;
}

ReportFigure settling_figure(const std::vector<MoveStudy>& moves) {
  ReportFigure f{.id = "settling",
                 .title = "Settling time of every profile",
                 .caption =
                     "Mean settling time to the band (Fig 12): the paper's measurements, the model, and the "
                     "model after ILC. No bar: not measured, or not settled within the window.",
                 .bars = true,
                 .bar_label = "settling time [ms]"};
  FigureSeries measured{.name = "paper (measured)"}, model{.name = "takt model"},
      learned{.name = "takt model + ILC"};
  const auto ms = [](std::optional<double> s) { return s ? *s * 1000.0 : std::nan(""); };
  for (const MoveStudy& m : moves) {
    for (const auto& c : m.candidates) {
      f.categories.push_back(m.move->name + ": " + c.name);
      measured.points.push_back({ms(c.paper_settling)});
      model.points.push_back({ms(c.sim.settling_time)});
      std::optional<double> after;
      for (const auto& [name, run] : m.ilc) {
        if (name == c.name) after = run.iterations.back().settling_time;
      }
      learned.points.push_back({ms(after)});
    }
  }
  f.series = {measured, model, learned};
  return f;
}

// ---- Step 6: the response-surface experiment ----------------------------------------------------

ReportSection rsm_section(const StudyProgress& progress) {
  progress("response surface: the quintic peak-jerk experiment (20 runs)");
  ReportSection s{.id = "rsm", .title = "6. Response surface of the quintic peak jerk (Tables 1–4)"};
  s.paragraphs.push_back(html_paragraph(
      "The paper's central composite experiment (3 factors, α = 1.4, 6 centre runs) on the quintic ramp at "
      "x1 = 1 s, x2 = 650 mm/s: the response is the largest |jerk| on the grid u = 0, 0.01, …, 1 (as the "
      "paper "
      "computed it), beside the exact peak found from the roots of the jerk's derivative. The models are "
      "fitted "
      "to the grid responses."));
  const auto runs = quintic_jerk_experiment();
  ReportTable t1{.id = "rsm-table1", .title = "Table 1: the experiment, the paper's responses and takt's"};
  t1.columns = {"run",
                "z1",
                "z2",
                "z3",
                "x3",
                "x4",
                "x5",
                "paper_response",
                "grid_peak_jerk",
                "difference",
                "exact_peak_jerk"};
  std::vector<std::vector<double>> z;
  std::vector<double> y;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    std::optional<double> printed;
    for (const auto& p : paper::kTable1) {
      if (std::equal(p.z.begin(), p.z.end(), r.coded.begin(), r.coded.end())) printed = p.response;
    }
    t1.add_row({double(i + 1), r.coded[0], r.coded[1], r.coded[2], r.ratios[0], r.ratios[1], r.ratios[2],
                cell(printed), r.grid_peak_jerk,
                printed ? TableCell(r.grid_peak_jerk - *printed) : TableCell{}, r.exact_peak_jerk});
    z.push_back(r.coded);
    y.push_back(r.grid_peak_jerk);
  }
  const ResponseSurface full = fit_response_surface(z, y);
  const ResponseSurface pooled = pool_response_surface(z, y);
  ReportTable t2{.id = "rsm-table2", .title = "Table 2: coefficients of determination [%]"};
  t2.note = "Pooled terms: ";
  for (const auto& d : pooled.dropped) t2.note += d + " ";
  t2.columns = {"model",    "r2",           "adj_r2",        "pred_r2",
                "paper_r2", "paper_adj_r2", "paper_pred_r2", "largest_difference"};
  const auto fit_row = [&](const char* name, const ResponseSurface& fit, const std::array<double, 3>& p) {
    const std::array<double, 3> ours = {100 * fit.r2, 100 * fit.adj_r2, 100 * fit.pred_r2};
    double largest = 0.0;
    for (std::size_t i = 0; i < 3; ++i) largest = std::max(largest, std::fabs(ours[i] - p[i]));
    t2.add_row({name, ours[0], ours[1], ours[2], p[0], p[1], p[2], largest});
  };
  fit_row("initial (full quadratic)", full, paper::kInitialFit);
  fit_row("final (pooled)", pooled, paper::kFinalFit);
  const auto anova_table = [](std::string id, std::string title, const ResponseSurface& s,
                              const std::vector<paper::AnovaRow>& published_rows) {
    ReportTable t{.id = std::move(id), .title = std::move(title)};
    t.columns = {"term", "df",           "adj_ss",  "adj_ms",  "f",
                 "p",    "paper_adj_ss", "paper_f", "paper_p", "f_difference"};
    for (const AnovaRow& r : s.anova) {
      const paper::AnovaRow* p = nullptr;
      for (const auto& row : published_rows) {
        if (row.term == r.term) p = &row;
      }
      t.add_row({r.term, double(r.df), r.adj_ss, r.adj_ms, cell(r.f), cell(r.p),
                 p ? TableCell(p->adj_ss) : TableCell{}, p ? cell(p->f) : TableCell{},
                 p ? cell(p->p) : TableCell{},
                 p && p->f && std::isfinite(r.f) ? TableCell(r.f - *p->f) : TableCell{}});
    }
    return t;
  };
  ReportTable t3 = anova_table("rsm-table3", "Table 3: ANOVA of the initial model", full, paper::table3());
  ReportTable t4 = anova_table("rsm-table4", "Table 4: ANOVA of the final model", pooled, paper::table4());
  ReportTable coefficients{.id = "rsm-coefficients", .title = "Coefficients of the final model (Eq 10)"};
  coefficients.columns = {"term", "coefficient"};
  for (std::size_t i = 0; i < pooled.terms.size(); ++i)
    coefficients.add_row({pooled.terms[i].name(), pooled.coefficients[i]});
  s.tables = {t1, t2, t3, t4, coefficients};
  return s;
}

// ---- The summary --------------------------------------------------------------------------------

Json candidate_json(const Candidate& c) {
  const auto number = [](std::optional<double> v) { return v ? Json(*v) : Json(nullptr); };
  return {{"profile", c.name},
          {"origin", c.origin},
          {"travel_time", c.metrics.travel_time},
          {"settling_time", number(c.sim.settling_time)},
          {"move_and_settle", number(c.sim.move_and_settle())},
          {"slip_margin", c.slip_factor},
          {"peak_acceleration", c.metrics.peak_acceleration},
          {"peak_deceleration", c.metrics.peak_deceleration},
          {"peak_jerk", std::isfinite(c.metrics.peak_jerk) ? Json(c.metrics.peak_jerk) : Json(nullptr)}};
}

// Why a move's recommendation won: its lead over the runner-up, and what ruled the others out.
std::string why(const MoveStudy& m) {
  std::map<std::string, std::vector<std::string>> rejected;  // reason -> profiles
  std::size_t qualified = 0;
  const Candidate* runner_up = nullptr;
  for (std::size_t i = 0; i < m.candidates.size(); ++i) {
    const Candidate& c = m.candidates[i];
    if (c.eligible) {
      ++qualified;
      if (m.recommended && i != *m.recommended &&
          (!runner_up || *c.sim.move_and_settle() < *runner_up->sim.move_and_settle()))
        runner_up = &c;
    } else {
      const std::string reason =
          c.verdict.rfind("slip factor", 0) == 0                 ? "slip margin under the safety factor"
          : c.verdict.rfind("the simulated wafer slips", 0) == 0 ? "the wafer slips"
                                                                 : "not settled in the window";
      rejected[reason].push_back(c.name);
    }
  }
  std::string text = m.move->name + ": ";
  if (m.recommended) {
    const Candidate& best = m.candidates[*m.recommended];
    text += best.name + " settles in " + format_significant(*best.sim.settling_time * 1000.0, 3) + " ms";
    if (runner_up) {
      text += " and finishes " +
              format_significant(*runner_up->sim.move_and_settle() - *best.sim.move_and_settle(), 3) +
              " s before the runner-up, " + runner_up->name + " (move-and-settle " +
              format_significant(*runner_up->sim.move_and_settle(), 5) + " s)";
    }
    text += ". ";
  }
  text += std::to_string(qualified) + " of " + std::to_string(m.candidates.size()) + " profiles qualify";
  for (const auto& [reason, names] : rejected) {
    text += "; " + reason + ": ";
    for (std::size_t i = 0; i < names.size(); ++i) text += (i ? ", " : "") + names[i];
  }
  return text + ".";
}

// Where the model and the paper's measurements part: more than a quarter apart, or one settles within
// the window and the other does not.
std::string model_caveat(const MoveStudy& m) {
  std::string parts;
  for (const auto& c : m.candidates) {
    if (!c.paper_settling) continue;
    const double measured = *c.paper_settling;
    if (c.sim.settling_time && std::fabs(*c.sim.settling_time - measured) <= 0.25 * measured) continue;
    if (!c.sim.settling_time && measured > m.robot.settling.window) continue;  // both outlast the window
    parts += (parts.empty() ? "" : "; ") + c.name + " (measured " + format_significant(measured * 1000.0, 3) +
             " ms, model " +
             (c.sim.settling_time ? format_significant(*c.sim.settling_time * 1000.0, 3) + " ms"
                                  : std::string("not settled")) +
             ")";
  }
  if (parts.empty()) return {};
  return "Where the model and the paper's measurements part, " + m.move->name + " move: " + parts +
         ". The recommendation is the model's; docs/robot-model.md says which parameters of the robot are "
         "known and which were chosen.";
}

ReportSection summary_section(const StudySpec& spec, const std::vector<MoveStudy>& moves) {
  ReportSection summary{.id = "summary", .title = "Summary: which profile this robot should run"};
  ReportTable t{.id = "summary", .title = "Recommended profile per move"};
  t.columns = {"move",
               "recommended profile",
               "travel time [s]",
               "settling time [ms]",
               "move-and-settle [s]",
               "slip margin (achieved safety factor)"};
  for (const MoveStudy& m : moves) {
    if (!m.recommended) {
      t.add_row({m.move->name, "none (no profile settles and keeps the wafer)", std::monostate{},
                 std::monostate{}, std::monostate{}, std::monostate{}});
      continue;
    }
    const Candidate& c = m.candidates[*m.recommended];
    t.add_row({m.move->name, c.name, c.metrics.travel_time, cell(*c.sim.settling_time * 1000.0),
               cell(c.sim.move_and_settle()), c.slip_factor});
  }
  summary.tables.push_back(t);
  summary.paragraphs.push_back(html_paragraph(
      "Recommended: the shortest move-and-settle (travel time + settling time on the simulated robot) among "
      "the "
      "profiles that settle within the window, whose simulated wafer does not slip, and that keep the slip "
      "safety factor of " +
      format_significant(spec.wafer.safety_factor, 3) + " against the real slip thresholds (friction μs = " +
      format_significant(spec.wafer.friction_coefficient, 3) +
      "). The tables below give every candidate's verdict."));
  for (const MoveStudy& m : moves) summary.paragraphs.push_back(html_paragraph(why(m)));
  for (const MoveStudy& m : moves) {
    const std::string caveat = model_caveat(m);
    if (!caveat.empty()) summary.paragraphs.push_back(html_paragraph(caveat));
  }
  for (const MoveStudy& m : moves) {
    if (m.move->paper == PaperMove::kNone) continue;
    const Candidate* q = find(m, "paper quintic");
    if (!q) continue;
    const double peak = m.move->rotary() ? q->peak_slip_acceleration : q->metrics.peak_acceleration;
    const double limit = m.move->rotary() ? paper::kRotationSlipLimit : paper::kLinearSlipLimit;
    summary.paragraphs.push_back(html_paragraph(
        "The paper's quintic profile for the " + m.move->name + " move peaks at " +
        format_significant(peak, 5) + " " + m.move->unit() + "/s² when computed exactly: " +
        format_significant(percent_difference(peak, limit), 3) + " % " + (peak > limit ? "over" : "under") +
        " its own limit of " + format_significant(limit, 4) + " " + m.move->unit() + "/s²."));
  }
  return summary;
}

}  // namespace

StudyResult run_study(const StudySpec& spec, const StudyProgress& progress_callback) {
  const auto start = std::chrono::steady_clock::now();
  const StudyProgress progress = [&](const std::string& line) {
    if (progress_callback) progress_callback(line);
  };
  std::vector<MoveStudy> moves(spec.moves.size());
  for (std::size_t i = 0; i < spec.moves.size(); ++i) {
    MoveStudy& m = moves[i];
    const StudyMove& move = spec.moves[i];
    m.move = &move;
    try {
      m.limits = move_limits(spec, move);
      m.robot = move_robot(spec, move);
      m.robot.validate();
      run_designs(spec, m, progress);
      run_asymmetric(spec, m, progress);
      add_comparators(spec, m, progress);
      run_settle_designs(spec, m, progress);
      simulate_all(m, progress);
      recommend(spec, m);
      run_learning(spec, m, progress);
    } catch (const InputError& e) {
      throw InputError("move \"" + move.name + "\": " + e.what());
    }
  }

  StudyResult result;
  Report& report = result.report;
  report.title = spec.title;
  report.summary = summary_section(spec, moves);

  ReportSection design{.id = "design", .title = "1. Bezier designs and the paper's Table 5"};
  design.paragraphs.push_back(html_paragraph(
      "NSGA-II over travel time and exact peak jerk (population " +
      std::to_string(spec.optimizer.population) + ", " + std::to_string(spec.optimizer.generations) +
      " generations, seed " + std::to_string(spec.optimizer.seed) +
      ") under the friction limit of Eq 6, ramp times within tc…2.5·tc; the knee is the front point farthest "
      "from the line through the front's ends."));
  ReportSection comparators{.id = "comparators", .title = "2. Comparators"};
  comparators.paragraphs.push_back(
      html_paragraph("S-curves with trapezoidal acceleration matched to the Bezier profiles in travel time "
                     "and cruise velocity "
                     "(jerk fraction " +
                     format_significant(spec.scurve_jerk_fraction, 4) +
                     "); the time-optimal jerk-limited S-curve under the slip limits with the peak jerk of "
                     "the first design's "
                     "knee; and that S-curve through a " +
                     std::string(to_string(spec.shaper)) + " input shaper tuned to the robot's first mode."));
  ReportSection slip{.id = "slip",
                     .title = "3. Slip thresholds and the asymmetric design (Table 8, Table 9)"};
  ReportSection simulation{.id = "simulation",
                           .title = "4. Simulation: settling, wafer slip, band energy (Tables 6, 7)"};
  simulation.paragraphs.push_back(
      html_paragraph("Every profile on the simulated robot (" + format_significant(spec.robot.rate, 3) +
                     " Hz servo, " + std::to_string(spec.robot.modes.size()) + " arm mode(s), first at " +
                     format_significant(spec.robot.modes.front().frequency, 3) +
                     " Hz). The model's settling times stand beside "
                     "the paper's measured ones; docs/robot-model.md says which of the model's parameters "
                     "are known and which "
                     "were chosen."));
  ReportSection learning{.id = "ilc", .title = "5. Iterative learning control (Fig 10–12)"};
  ReportSection beyond{.id = "move-and-settle",
                       .title = "7. Beyond the paper: designing for move-and-settle"};
  beyond.paragraphs.push_back(html_paragraph(
      "What a fab pays for is travel plus settling, on arms whose frequency drifts. These designs minimise "
      "move-and-settle on the robot directly (the settling model: the convolution of each command with the "
      "servo "
      "and modes, no time stepping), once for the nominal arm and once for the worst case over ±20 % of its "
      "frequency, under the same slip limits."));
  for (const MoveStudy& m : moves) {
    design.tables.push_back(design_table(m));
    if (published(*m.move)) design.tables.push_back(paper_exact_table(m));
    design.figures.push_back(pareto_figure(m));
    comparators.tables.push_back(profiles_table(spec, m));
    for (const auto& [group, members] : figure_groups(m)) {
      comparators.figures.push_back(profiles_figure(m, group, members));
      simulation.figures.push_back(residual_figure(m, false, group, members));
    }
    if (m.move->asymmetric) slip.tables.push_back(asymmetric_table(m));
    simulation.tables.push_back(simulation_table(m));
    simulation.figures.push_back(spectrum_figure(m));
    beyond.tables.push_back(settle_table(m));
    beyond.figures.push_back(sensitivity_figure(m));
    if (!m.ilc.empty()) {
      learning.tables.push_back(ilc_table(spec, m));
      learning.figures.push_back(ilc_figure(m));
      learning.figures.push_back(residual_figure(m, true));
    }
  }
  slip.tables.insert(slip.tables.begin(), slip_table(spec, moves));
  const ReportTable energy = band_energy_table(moves);
  if (!energy.rows.empty()) simulation.tables.push_back(energy);
  simulation.figures.push_back(settling_figure(moves));
  report.sections = {design, comparators, slip, simulation, learning, rsm_section(progress), beyond};

  Json summary;
  summary["title"] = spec.title;
  summary["moves"] = Json::array();
  for (const MoveStudy& m : moves) {
    Json move{{"name", m.move->name}, {"unit", m.move->unit()}, {"rotary", m.move->rotary()}};
    move["recommended"] = m.recommended ? candidate_json(m.candidates[*m.recommended]) : Json(nullptr);
    move["required_safety_factor"] = spec.wafer.safety_factor;
    move["acceleration_limit"] = m.limits.safe.acceleration;
    move["deceleration_limit"] = m.limits.safe.deceleration;
    move["candidates"] = Json::array();
    for (const auto& c : m.candidates) {
      Json j = candidate_json(c);
      j["verdict"] = c.verdict;
      move["candidates"].push_back(j);
    }
    summary["moves"].push_back(move);
  }
  summary["seed"] = spec.optimizer.seed;
  summary["wall_time"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.summary_json = summary.dump(2) + "\n";
  for (const MoveStudy& m : moves) {
    result.summary_text += m.move->name + ": ";
    if (!m.recommended) {
      result.summary_text += "no profile settles within the window and keeps the wafer from slipping\n";
      continue;
    }
    const Candidate& c = m.candidates[*m.recommended];
    result.summary_text += c.name + " (travel " + format_significant(c.metrics.travel_time, 5) +
                           " s, settling " + format_significant(*c.sim.settling_time * 1000.0, 4) +
                           " ms, move-and-settle " + format_significant(*c.sim.move_and_settle(), 5) +
                           " s, slip margin " + format_significant(c.slip_factor, 4) + ")\n";
  }
  report.extra_files = {{"study.toml", format_study_spec(spec)}, {"summary.json", result.summary_json}};
  return result;
}

}  // namespace takt
