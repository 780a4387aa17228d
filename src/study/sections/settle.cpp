// Section 7 (beyond the paper): move-and-settle by the settling model, and its sensitivity to drift.
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <cmath>

#include "../study_sections.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/profile/trapezoid.hpp"
#include "takt/sim/noisy_settling.hpp"
#include "takt/sim/settling_model.hpp"

namespace takt::study {
namespace {

// The sensitivity figure's sweep of the mode's frequency: 0.6…1.4 × nominal in 41 points.
constexpr double kSweepLo = 0.6;
constexpr double kSweepHi = 1.4;
constexpr int kSweepPoints = 41;

// The fastest rotation by θ with √(α² + ω⁴) ≤ L and ω ≤ ω_max, no jerk limit: accelerate at
// α = √(L² − ω⁴) (all the limit leaves), cruise, decelerate alike. Accelerating to ω sweeps
// ½·asin(ω²/L), in closed form, and takes ∫₀^ω dw/√(L² − w⁴), by tanh-sinh quadrature (which
// handles the end where ω² = L).
double fastest_rotation(double theta, double limit, double omega_max) {
  double peak = std::min(omega_max, std::sqrt(limit));
  const double ramps_angle = std::asin(std::min(1.0, peak * peak / limit));  // both ramps
  if (ramps_angle > theta) peak = std::sqrt(limit * std::sin(theta));
  const double ramp_angle = 0.5 * std::asin(std::min(1.0, peak * peak / limit));
  boost::math::quadrature::tanh_sinh<double> integrator;
  const double ramp_time = integrator.integrate(
      [limit](double w) { return 1.0 / std::sqrt(limit * limit - w * w * w * w); }, 0.0, peak);
  return 2.0 * ramp_time + std::max(0.0, theta - 2.0 * ramp_angle) / peak;
}

// No profile under the slip limits moves faster, and none settles in no time: the trapezoid at the
// slip limits (a rotation: within √(α² + ω⁴), the slower of its two limits), with no settling.
double lower_bound(const MoveStudy& m) {
  const double v = m.move->velocity, a = m.limits.safe.acceleration, d = m.limits.safe.deceleration;
  if (m.move->rotary()) return fastest_rotation(m.move->distance, std::min(a, d), v);
  return trapezoid_profile(m.move->distance, {.velocity = v, .acceleration = a, .deceleration = d})
      .duration();
}

// Every profile section 7 compares: the candidates, then the shaped designs and comparators.
std::vector<std::pair<std::string, const Profile*>> compared(const MoveStudy& m) {
  std::vector<std::pair<std::string, const Profile*>> out;
  for (const auto& c : m.candidates) out.emplace_back(c.name, &c.profile);
  for (const auto& s : m.shaped) out.emplace_back(s.name, &s.profile);
  return out;
}

ReportTable settle_table(const MoveStudy& m) {
  ReportTable t{
      .id = "move-and-settle-" + m.move->name,
      .title = "Move-and-settle by the settling model, " + m.move->name +
               " move: nominal and over the mode's frequency ±20 %",
      .note =
          "The settling model (docs/design-spec.md): the convolution of the command with the robot's "
          "servo and modes, each settling time its mean over the laser noise as the designs score it "
          "(the simulation table's is the mean of its noisy repeats). The "
          "move-and-settle designs minimise the nominal figure, the robust design the worst over "
          "0.8…1.2 × the frequency; the shaped designs search a base and an input shaper together, "
          "beside the trapezoid and time-optimal comparators through each shaper at the nominal mode. "
          "Lower bound, with no settling: the trapezoid at the slip limits; for a rotation the fastest "
          "one within √(α² + ω⁴) and the velocity limit, accelerating at all the limit leaves."};
  t.columns = {"profile", "travel_time", "settling_time", "move_and_settle", "worst_move_and_settle_20pct"};
  const SettlingObjective worst(m.robot, study_robust_range(), SettlingObjective::Against::kJerk);
  const SettlingModel nominal(m.robot);
  for (const auto& [name, profile] : compared(m)) {
    const SettlingPrediction p = nominal.predict(*profile);
    t.add_row({name, p.travel_time, cell(mean_noisy_settling(p, m.robot)),
               mean_noisy_move_and_settle(p, m.robot), worst.score(*profile).robust});
  }
  const double bound = lower_bound(m);
  t.add_row({"lower bound: fastest move within the slip limits", bound, 0.0, bound, bound});
  add_headings(t, m.move->unit());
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
    if (c.origin == Origin::kPaper || c.key.role == Role::kMatchedSCurve) continue;
    FigureSeries s{.name = c.name, .style = Style::kLines};
    for (const SensitivityPoint& p :
         settling_sensitivity(c.profile, m.robot, kSweepLo, kSweepHi, kSweepPoints))
      s.points.push_back({p.multiple, p.prediction.settling_time.value_or(p.prediction.envelope_settling)});
    f.series.push_back(std::move(s));
  }
  for (const auto& e : m.shaped) {
    if (e.origin != Origin::kDesign) continue;
    FigureSeries s{.name = e.name, .style = Style::kLines};
    for (const SensitivityPoint& p :
         settling_sensitivity(e.profile, m.robot, kSweepLo, kSweepHi, kSweepPoints))
      s.points.push_back({p.multiple, p.prediction.settling_time.value_or(p.prediction.envelope_settling)});
    f.series.push_back(std::move(s));
  }
  return f;
}

// Which family won, nominally and in the worst case, and why: the winner's split into travel and
// settling, against the lower bound.
std::string winner_paragraph(const MoveStudy& m) {
  const SettlingModel nominal(m.robot);
  const SettlingObjective worst(m.robot, study_robust_range(), SettlingObjective::Against::kJerk);
  const double bound = lower_bound(m);
  std::string best_name, robust_name;
  double best = INFINITY, robust = INFINITY;
  SettlingPrediction best_split;
  bool best_shaped = false;
  for (const auto& [name, profile] : compared(m)) {
    const SettlingPrediction p = nominal.predict(*profile);
    const double figure = mean_noisy_move_and_settle(p, m.robot);
    if (figure < best) {
      best = figure;
      best_name = name;
      best_split = p;
      best_shaped = profile->shaped() != nullptr;
    }
    const double w = worst.score(*profile).robust;
    if (w < robust) {
      robust = w;
      robust_name = name;
    }
  }
  std::string text = m.move->name + ": the fastest move-and-settle is the " + best_name + "'s, " +
                     format_significant(best, 5) + " s (" + format_significant(best / bound, 4) +
                     " × the lower bound): " + format_significant(best_split.travel_time, 5) +
                     " s of travel and " + format_significant(1e3 * (best - best_split.travel_time), 4) +
                     " ms of settling. ";
  text += best_shaped
              ? "Its base runs at or near the slip limits, and its shaper cancels the mode's residual at the "
                "cost of the shaper's own length, shorter than any smooth profile's longer ramps. "
              : "Its own ramps keep the mode's excitation low enough without a shaper. ";
  text += "Over ±20 % of the mode's frequency the best worst case is the " + robust_name + "'s, " +
          format_significant(robust, 5) + " s (" + format_significant(robust / bound, 4) +
          " × the lower bound): a shaper tuned for one frequency loses its cancellation as the mode drifts, "
          "so the robust winner trades nominal speed for a residual that stays small across the range.";
  return text;
}

}  // namespace

ReportSection settle_section(const std::vector<MoveStudy>& moves) {
  ReportSection beyond{.id = "move-and-settle",
                       .title = "7. Beyond the paper: designing for move-and-settle"};
  beyond.paragraphs.push_back(html_paragraph(
      "What a fab pays for is travel plus settling, on arms whose frequency drifts. These designs minimise "
      "move-and-settle on the robot directly (the settling model: the convolution of each command with the "
      "servo "
      "and modes, no time stepping), once for the nominal arm and once for the worst case over ±20 % of its "
      "frequency, under the same slip limits."));
  for (const MoveStudy& m : moves) {
    beyond.paragraphs.push_back(html_paragraph(winner_paragraph(m)));
    beyond.tables.push_back(settle_table(m));
    beyond.figures.push_back(sensitivity_figure(m));
  }
  return beyond;
}

}  // namespace takt::study
