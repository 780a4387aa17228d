// Section 2: every profile's exact figures, and the profiles themselves.
#include "../study_sections.hpp"
#include "takt/profile/sampling.hpp"

namespace takt::study {
namespace {

constexpr double kPlotRate = 500.0;  // Hz, sampling of the profile figures

ReportTable profiles_table(const StudySpec& spec, const MoveStudy& m) {
  const StudyMove& move = *m.move;
  ReportTable t{
      .id = "profiles-" + move.name,
      .title = "Every profile of the " + move.name + " move: exact figures (" + move.unit() + ", s)",
      .note = std::string("Slip margin: the real slip threshold over the profile's peak (") +
              (move.rotary() ? "√(α² + ω⁴)·r against μs·g"
                             : "acceleration against a_s1, deceleration against a_s2 of Eq 12–13") +
              "), i.e. the safety factor the profile keeps; the study asks for " +
              format_significant(spec.safety_factor, 4) + "."};
  t.columns = {"profile",           "origin",        "kind",
               "travel_time",       "peak_velocity", "peak_acceleration",
               "peak_deceleration", "peak_jerk",     "slip_factor"};
  for (const auto& c : m.candidates) {
    t.add_row({c.name, std::string(to_string(c.origin)),
               std::string(to_string(c.profile.kind())) + (c.profile.shaped() ? " (shaped)" : ""),
               c.metrics.travel_time, c.metrics.peak_velocity, c.metrics.peak_acceleration,
               c.metrics.peak_deceleration, cell(c.metrics.peak_jerk), c.slip_factor});
  }
  add_headings(t, move.unit());
  return t;
}

ReportFigure profiles_figure(const MoveStudy& m, const FigureGroup& group) {
  const StudyMove& move = *m.move;
  const std::string u = move.unit();
  ReportFigure f{.id = "profiles-" + move.name + (group.id.empty() ? "" : "-" + group.id),
                 .title = "Velocity, acceleration and jerk, " + move.name + " move" + group_title(group.id),
                 .caption = "The profiles of the " + move.name + " move" + group_title(group.id) +
                            ", sampled at " + format_significant(kPlotRate, 3) + " Hz."};
  f.columns = {"time", "velocity", "acceleration", "jerk"};
  f.panels = {{.x = 0, .y = 1, .x_label = "time [s]", .y_label = "velocity [" + u + "/s]"},
              {.x = 0, .y = 2, .x_label = "time [s]", .y_label = "acceleration [" + u + "/s^2]"},
              {.x = 0, .y = 3, .x_label = "time [s]", .y_label = "jerk [" + u + "/s^3]"}};
  for (const Candidate* c : group.members) {
    FigureSeries s{.name = c->name, .style = Style::kLines};
    for (const Sample& p : sample(c->profile, kPlotRate))
      s.points.push_back({p.time, p.state.velocity, p.state.acceleration, p.state.jerk});
    f.series.push_back(std::move(s));
  }
  return f;
}

}  // namespace

ReportSection comparators_section(const StudySpec& spec, const std::vector<MoveStudy>& moves) {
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
  for (const MoveStudy& m : moves) {
    comparators.tables.push_back(profiles_table(spec, m));
    for (const FigureGroup& group : figure_groups(m))
      comparators.figures.push_back(profiles_figure(m, group));
  }
  return comparators;
}

}  // namespace takt::study
