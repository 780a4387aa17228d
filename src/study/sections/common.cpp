// What several sections share: number words, the figures' groups, the residual-vibration figure.
#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>

#include "../study_sections.hpp"

namespace takt::study {
namespace {

constexpr double kResidualPlotRate = 2000.0;  // Hz: the residual figures' points per second

// Column names and their headings; {u} is the move's unit.
constexpr std::pair<std::string_view, std::string_view> kHeadings[] = {
    {"accel_time", "accel ramp x1 [s]"},
    {"velocity", "cruise velocity x2 [{u}/s]"},
    {"ratios", "shape ratios"},
    {"accel_ratios", "accel shape ratios"},
    {"decel_time", "decel ramp time [s]"},
    {"decel_ratios", "decel shape ratios"},
    {"travel_time", "travel time [s]"},
    {"exact_travel_time", "exact travel time [s]"},
    {"printed_travel_time", "travel time printed by the paper [s]"},
    {"design_vs_printed_percent", "design vs printed [%]"},
    {"peak_velocity", "peak velocity [{u}/s]"},
    {"peak_acceleration", "peak acceleration [{u}/s²]"},
    {"peak_deceleration", "peak deceleration [{u}/s²]"},
    {"peak_jerk", "peak jerk [{u}/s³]"},
    {"acceleration_limit", "acceleration limit [{u}/s²]"},
    {"paper_limit", "the paper's limit [{u}/s²]"},
    {"excess_percent", "excess [%]"},
    {"slip_factor", "slip margin (achieved safety factor)"},
    {"settling_time", "settling time [s]"},
    {"move_and_settle", "move-and-settle [s]"},
    {"worst_move_and_settle_20pct", "worst move-and-settle over ±20 % [s]"},
    {"paper_settling_time", "the paper's measured settling [s]"},
    {"settling_difference", "model − paper [s]"},
    {"residual_peak_mm", "residual peak [mm]"},
    {"max_tracking_error", "max tracking error [{u}]"},
    {"wafer_slip_mm", "wafer slip [mm]"},
    {"energy_11.5_12.5", "residual energy 11.5–12.5 Hz [mm²·s²]"},
    {"energy_11.9_12.1", "residual energy 11.9–12.1 Hz [mm²·s²]"},
    {"difference_percent", "difference [%]"},
    {"s_curve", "S-curve"},
    {"bezier", "Bezier"},
    {"ratio", "Bezier / S-curve"},
    {"paper_bezier", "paper: Bezier"},
    {"paper_s_curve", "paper: S-curve"},
    {"paper_ratio", "paper: Bezier / S-curve"},
    {"rms_error", "rms tracking error [{u}]"},
    {"max_error", "max tracking error [{u}]"},
    {"paper_response", "the paper's response [mm/s³]"},
    {"grid_peak_jerk", "peak jerk on the u grid [mm/s³]"},
    {"difference", "grid − paper [mm/s³]"},
    {"exact_peak_jerk", "exact peak jerk [mm/s³]"},
    {"r2", "R² [%]"},
    {"adj_r2", "adjusted R² [%]"},
    {"pred_r2", "predicted R² [%]"},
    {"paper_r2", "paper: R² [%]"},
    {"paper_adj_r2", "paper: adjusted R² [%]"},
    {"paper_pred_r2", "paper: predicted R² [%]"},
    {"largest_difference", "largest difference [points]"},
    {"df", "degrees of freedom"},
    {"adj_ss", "adjusted SS"},
    {"adj_ms", "adjusted MS"},
    {"f", "F"},
    {"paper_adj_ss", "paper: adjusted SS"},
    {"paper_f", "paper: F"},
    {"paper_p", "paper: p"},
    {"f_difference", "F − the paper's F"},
    {"takt", "takt"},
};

std::string heading(const std::string& column, const std::string& unit) {
  for (const auto& [name, words] : kHeadings) {
    if (name != column) continue;
    std::string text(words);
    constexpr std::string_view kUnit = "{u}";
    for (std::size_t at = text.find(kUnit); at != std::string::npos; at = text.find(kUnit, at + unit.size()))
      text.replace(at, kUnit.size(), unit);
    return text;
  }
  std::string text = column;  // a plain word or a name without units: its words
  std::replace(text.begin(), text.end(), '_', ' ');
  return text;
}

}  // namespace

void add_headings(ReportTable& table, const std::string& unit) {
  table.headings.clear();
  for (const auto& c : table.columns) table.headings.push_back(heading(c, unit));
}

std::string ratios_text(std::span<const double> ratios) {
  std::string out;
  for (double r : ratios) out.append(out.empty() ? "" : " ").append(format_significant(r, 4));
  return out;
}

double percent_difference(double value, double reference) {
  return 100.0 * (value - reference) / reference;
}

double saving_percent(double time, double reference) {
  return (1.0 - time / reference) * 100.0;
}

std::string leg_name(const CycleLeg& leg) {
  return leg.leg.from.name + " → " + leg.leg.to.name;
}

std::vector<FigureGroup> figure_groups(const MoveStudy& m) {
  const bool papers_move = published(*m.move) != nullptr;
  FigureGroup paper{.id = "paper"}, takt{.id = "takt"};
  for (const auto& c : m.candidates) {
    // The paper's S-curves are those matched to its own profiles, i.e. every matched one on its moves.
    const bool papers = c.origin == Origin::kPaper || (papers_move && c.key.role == Role::kMatchedSCurve);
    (papers ? paper : takt).members.push_back(&c);
  }
  if (paper.members.empty()) return {{.id = "", .members = takt.members}};
  return {paper, takt};
}

std::string group_title(const std::string& group) {
  if (group == "paper") return " (the paper's profiles and S-curves)";
  if (group == "takt") return " (takt's designs and comparators)";
  return "";
}

ReportFigure residual_figure(const MoveStudy& m, bool with_ilc, const FigureGroup& group) {
  const StudyMove& move = *m.move;
  ReportFigure f{.id = std::string(with_ilc ? "ilc-residual-" : "residual-") + move.name +
                       (group.id.empty() ? "" : "-" + group.id),
                 .title = std::string(with_ilc ? "Residual vibration with ILC, " : "Residual vibration, ") +
                          move.name + " move" + group_title(group.id),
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
  const auto add = [&](const std::string& name, const SimulationResult& sim) {
    FigureSeries s{.name = name, .style = Style::kLines};
    const std::size_t step =
        std::max<std::size_t>(1, std::size_t(std::lround(m.robot.rate / kResidualPlotRate)));
    std::size_t k = 0;
    for (const auto& p : sim.timeseries) {
      if (p.t >= sim.travel_time && k++ % step == 0) s.points.push_back({p.t - sim.travel_time, p.tip});
    }
    f.series.push_back(std::move(s));
  };
  if (with_ilc) {
    for (const LearningRun& l : m.learning) add(m.candidates[l.candidate].name + " + ILC", l.sim);
  } else {
    for (const Candidate* c : group.members) add(c->name, c->sim);
  }
  return f;
}

}  // namespace takt::study
