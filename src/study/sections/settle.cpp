// Section 7 (beyond the paper): move-and-settle by the settling model, and its sensitivity to drift.
#include "../study_sections.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/profile/trapezoid.hpp"
#include "takt/sim/settling_model.hpp"

namespace takt::study {
namespace {

// The sensitivity figure's sweep of the mode's frequency: 0.6…1.4 × nominal in 41 points.
constexpr double kSweepLo = 0.6;
constexpr double kSweepHi = 1.4;
constexpr int kSweepPoints = 41;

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
  const SettlingObjective worst(m.robot, study_robust_range(), SettlingObjective::Against::kJerk);
  const SettlingModel nominal(m.robot);
  for (const auto& c : m.candidates) {
    const SettlingPrediction p = nominal.predict(c.profile);
    t.add_row(
        {c.name, p.travel_time, cell(p.settling_time), p.move_and_settle(), worst.score(c.profile).robust});
  }
  const MotionLimits limits{.velocity = m.move->velocity,
                            .acceleration = m.limits.safe.acceleration,
                            .deceleration = m.limits.safe.deceleration};
  const double bound = trapezoid_profile(m.move->distance, limits).duration();
  t.add_row({"lower bound: trapezoid at the slip limits", bound, 0.0, bound, bound});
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
  return f;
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
    beyond.tables.push_back(settle_table(m));
    beyond.figures.push_back(sensitivity_figure(m));
  }
  return beyond;
}

}  // namespace takt::study
