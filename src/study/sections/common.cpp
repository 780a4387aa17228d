// What several sections share: number words, the figures' groups, the residual-vibration figure.
#include <algorithm>
#include <cmath>

#include "../study_sections.hpp"

namespace takt::study {
namespace {

constexpr double kResidualPlotRate = 2000.0;  // Hz: the residual figures' points per second

}  // namespace

std::string ratios_text(std::span<const double> ratios) {
  std::string out;
  for (double r : ratios) out.append(out.empty() ? "" : " ").append(format_significant(r, 4));
  return out;
}

double percent_difference(double value, double reference) {
  return 100.0 * (value - reference) / reference;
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
