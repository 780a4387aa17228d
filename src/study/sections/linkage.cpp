// Section 8's second half (beyond the paper): the route on a frog-leg or SCARA arm, limited at its
// motors, beside the cell's own robot.
#include <algorithm>
#include <cmath>

#include "../study_sections.hpp"
#include "takt/coordinated/motor_extremes.hpp"
#include "takt/coordinated/path.hpp"

namespace takt::study {
namespace {

// The figure samples the motors every 5 ms.
constexpr double kMotorStep = 0.005;

std::string arm_name(const LinkageStudy& l) {
  return std::string(to_string(l.spec->cell.kinematics.kind()));
}

ReportTable linkage_legs_table(const CellStudy& c, const LinkageStudy& l) {
  ReportTable t{
      .id = "linkage-transfers",
      .title = "The route's transfers on the " + arm_name(l) + " arm, limited at its motors",
      .note =
          "Designed: every candidate as much slower as its motors need. Scaled polar: the design for "
          "the polar robot the motors allow at home radius, at rest, then slowed uniformly by k "
          "until every motor limit holds (what a polar planner gives). Path bound: the designed "
          "travel's own curve run time-optimally, jerk unbounded. Last column: the cell's own "
          "design run on this arm as it is."};
  t.columns = {"leg",
               "loaded",
               "polar_robot_time",
               "transfer_time",
               "scaled_polar_time",
               "scaled_polar_factor",
               "arm_saving_percent",
               "motor_limit_ratio",
               "travel_over_path_bound",
               "polar_design_motor_limit_ratio"};
  t.headings = {"leg",
                "carries a wafer",
                "cell's own robot [s]",
                "designed [s]",
                "scaled polar [s]",
                "slow-down k",
                "arm saving [%]",
                "motor-limit ratio",
                "travel / path bound",
                "cell's design here: motor-limit ratio"};
  for (std::size_t i = 0; i < l.cycle.legs.size(); ++i) {
    const CycleLeg& leg = l.cycle.legs[i];
    const TransferRun& d = leg.designed;
    std::optional<double> reference, factor, saving, bound;
    if (leg.scaled_polar) {
      reference = leg.scaled_polar->run.settled_time();
      factor = leg.scaled_polar->factor;
      if (reference) saving = saving_percent(d.transfer_time, *reference);
    }
    if (leg.path_lower_bound) bound = d.travel_time / leg.path_lower_bound->time;
    const std::optional<double> ratio = d.motors ? std::optional(d.motors->worst_ratio()) : std::nullopt;
    // The same route: the cell's own cycle has the same legs in the same order.
    const bool same = i < c.cycle.legs.size();
    const std::optional<double> own =
        same ? std::optional(c.cycle.legs[i].designed.transfer_time) : std::nullopt;
    const std::optional<double> own_ratio = same ? l.polar_leg_ratio[i] : std::nullopt;
    t.add_row({leg_name(leg), leg.leg.loaded ? "yes" : "no", cell(own), d.transfer_time, cell(reference),
               cell(factor), cell(saving), cell(ratio), cell(bound), cell(own_ratio)});
  }
  return t;
}

ReportTable linkage_cycle_table(const CellStudy& c, const LinkageStudy& l) {
  ReportTable t{.id = "linkage-cycle",
                .title = "The route's cycle on the cell's own robot and on the " + arm_name(l) + " arm",
                .note =
                    "The same pull schedule. Last row: the cell's own cycle run on this arm as it is — how "
                    "far over its motors it goes (" +
                    (l.unavailable ? *l.unavailable : std::string("a ratio over 1: it cannot")) + ")."};
  t.columns = {"figure", "own_robot", "linkage"};
  t.headings = {"figure", "cell's own robot", arm_name(l) + " arm"};
  t.add_row({"robot cycle time [s]", c.cycle.robot_cycle_time, l.cycle.robot_cycle_time});
  t.add_row({"wafers per hour", c.cycle.wafers_per_hour, l.cycle.wafers_per_hour});
  t.add_row(
      {"bottleneck: " + c.cycle.bottleneck + " / " + l.cycle.bottleneck, std::monostate{}, std::monostate{}});
  t.add_row({"the cell's cycle on this arm: motor-limit ratio", std::monostate{}, cell(l.polar_cycle_ratio)});
  return t;
}

// |motor rates| of a motion every kMotorStep, on the linkage.
FigureSeries motor_series(std::string name, Style style, const PathSpec& spec, const Kinematics& k,
                          std::size_t motor) {
  FigureSeries s{.name = std::move(name), .style = style};
  const Path path(spec);
  for (double t = 0.0;; t += kMotorStep) {
    const double at = std::min(t, path.duration());
    const JointJets q = k.motor_jets(polar_jets(path.at(at)));
    s.points.push_back({at, std::abs((motor == 0 ? q.first : q.second)[1])});
    if (at == path.duration()) break;
  }
  return s;
}

ReportFigure motor_figure(const CellStudy& c, const LinkageStudy& l, std::size_t plotted) {
  const CycleLeg& leg = l.cycle.legs[plotted];
  const Kinematics& k = l.spec->cell.kinematics;
  ReportFigure f{.id = "linkage-motors",
                 .title = "The motors' speeds against their limits, " + leg_name(leg) + " on the " +
                          arm_name(l) + " arm",
                 .caption =
                     "|q̇| of both motors: the design for these motors (lines) and the cell's own design "
                     "run on this arm as it is (dashed), with each motor's velocity limit."};
  f.columns = {"t", "speed"};
  f.panels = {
      {.x = 0,
       .y = 1,
       .x_label = "time [s]",
       .y_label = "motor speed [rad/s]",
       .reference_lines = {l.spec->cell.motor_limits[0].velocity, l.spec->cell.motor_limits[1].velocity}}};
  for (std::size_t m = 0; m < kMotors; ++m)
    f.series.push_back(
        motor_series("motor " + std::to_string(m + 1) + " designed", Style::kLines, leg.designed.path, k, m));
  if (plotted < l.polar_leg_ratio.size() && l.polar_leg_ratio[plotted]) {
    for (std::size_t m = 0; m < kMotors; ++m)
      f.series.push_back(motor_series("motor " + std::to_string(m + 1) + " cell's design", Style::kDashed,
                                      c.cycle.legs[plotted].designed.path, k, m));
  }
  return f;
}

}  // namespace

void add_linkage(ReportSection& s, const CellStudy& c) {
  if (!c.linkage) return;
  const LinkageStudy& l = *c.linkage;
  s.paragraphs.push_back(html_paragraph(
      "Most handlers are frog-leg or SCARA arms: two motors move the hand through a linkage, and their "
      "drives limit the motors, not r and θ. The radial speed a motor allows falls as the arm straightens, "
      "and turning while extending draws on the same motors (docs/cell-spec.md, \"Kinematics\"). The same "
      "route on such an arm: each transfer designed for its motors, beside what a polar planner would "
      "give."));
  s.tables.push_back(linkage_legs_table(c, l));
  s.tables.push_back(linkage_cycle_table(c, l));
  if (c.plotted) s.figures.push_back(motor_figure(c, l, *c.plotted));
}

}  // namespace takt::study
