// Section 1: the Bezier designs beside the paper's Table 5, and its profiles evaluated exactly.
#include "../study_sections.hpp"
#include "takt/profile/bezier_profile.hpp"

namespace takt::study {
namespace {

ReportTable design_table(const MoveStudy& m) {
  const StudyMove& move = *m.move;
  ReportTable t{.id = "design-" + move.name,
                .title = "Knees of the designed Pareto fronts beside the paper's Table 5 (" + move.name +
                         ", " + move.unit() + ")",
                .note = "Designed under the friction limit of Eq 6 (" +
                        format_significant(m.limits.design.acceleration, 5) + " " + move.unit() +
                        "/s²), peak acceleration computed exactly. Paper rows: the published parameters "
                        "evaluated exactly, beside the travel time the paper prints and how far the design's "
                        "travel time is from it."};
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
    const Candidate* knee = find(m, {Role::kSymmetricDesign, degree});
    const BezierProfile& b = *knee->profile.bezier();
    t.add_row({knee->name, b.accel().time(), b.velocity(), ratios_text(b.accel().ratios()),
               knee->metrics.travel_time, knee->metrics.peak_jerk, knee->metrics.peak_acceleration,
               m.limits.design.acceleration, std::monostate{}, std::monostate{}});
    if (const Candidate* p = find(m, {Role::kPublished, degree})) {
      const BezierProfile& pb = *p->profile.bezier();
      const double printed = p->published->printed_travel_time;
      t.add_row({p->name, pb.accel().time(), pb.velocity(), ratios_text(pb.accel().ratios()),
                 p->metrics.travel_time, p->metrics.peak_jerk, p->metrics.peak_acceleration,
                 m.limits.design.acceleration, printed,
                 percent_difference(knee->metrics.travel_time, printed)});
    }
  }
  add_headings(t, move.unit());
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
  for (const auto& c : m.candidates) {
    if (c.origin != Origin::kPaper) continue;
    const double peak = rotary ? c.peak_slip_acceleration : c.metrics.peak_acceleration;
    t.add_row({c.name, c.published->printed_travel_time, c.metrics.travel_time, peak, implied,
               percent_difference(peak, implied)});
  }
  add_headings(t, move.unit());
  return t;
}

FigureSeries front_series(const std::string& name, const DesignResult& result) {
  FigureSeries front{.name = name, .style = Style::kPoints};
  for (const auto& p : result.front) front.points.push_back({p.objectives[0], p.objectives[1]});
  return front;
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
  for (const auto& [degree, result] : m.designs)
    f.series.push_back(front_series(degree_name(degree) + " front", result));
  for (const auto& [name, result] : m.asymmetric_fronts)
    f.series.push_back(front_series(name + " front", result));
  for (const auto& c : m.candidates) {
    if (c.origin == Origin::kComparator) continue;
    f.series.push_back({.name = c.name,
                        .style = Style::kLargePoints,
                        .points = {{c.metrics.travel_time, c.metrics.peak_jerk}}});
  }
  return f;
}

}  // namespace

ReportSection designs_section(const StudySpec& spec, const std::vector<MoveStudy>& moves) {
  ReportSection design{.id = "design", .title = "1. Bezier designs and the paper's Table 5"};
  design.paragraphs.push_back(html_paragraph(
      "NSGA-II over travel time and exact peak jerk (population " +
      std::to_string(spec.optimizer.population) + ", " + std::to_string(spec.optimizer.generations) +
      " generations, seed " + std::to_string(spec.optimizer.seed) +
      ") under the friction limit of Eq 6, ramp times within tc…2.5·tc; the knee is the front point farthest "
      "from the line through the front's ends."));
  for (const MoveStudy& m : moves) {
    design.tables.push_back(design_table(m));
    if (published(*m.move)) design.tables.push_back(paper_exact_table(m));
    design.figures.push_back(pareto_figure(m));
  }
  return design;
}

}  // namespace takt::study
