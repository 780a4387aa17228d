// Section 5: iterative learning control (Fig 10–12).
#include "../study_sections.hpp"

namespace takt::study {
namespace {

ReportTable ilc_table(const StudySpec& spec, const MoveStudy& m) {
  ReportTable t{.id = "ilc-" + m.move->name,
                .title = "Iterative learning control, " + m.move->name + " move (Fig 10–12)",
                .note = "Gain " + format_significant(spec.ilc.gain, 3) + ", Q-filter cut-off " +
                        format_significant(spec.ilc.cutoff, 3) +
                        " Hz; iteration 0 is the plain profile. Errors: "
                        "reference − encoder over the move and the window."};
  t.columns = {"profile", "iteration", "rms_error", "max_error", "settling_time", "status"};
  for (const LearningRun& l : m.learning) {
    const std::string& name = m.candidates[l.candidate].name;
    for (std::size_t k = 0; k < l.run.iterations.size(); ++k) {
      const IlcIteration& it = l.run.iterations[k];
      t.add_row({name, double(k), it.rms_error, it.max_error, cell(it.settling_time),
                 k + 1 == l.run.iterations.size() ? l.run.status : std::string()});
    }
  }
  add_headings(t, m.move->unit());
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
  for (const LearningRun& l : m.learning) {
    FigureSeries s{.name = m.candidates[l.candidate].name, .style = Style::kLinesPoints};
    for (std::size_t k = 0; k < l.run.iterations.size(); ++k)
      s.points.push_back({double(k), l.run.iterations[k].rms_error});
    f.series.push_back(std::move(s));
  }
  return f;
}

}  // namespace

ReportSection learning_section(const StudySpec& spec, const std::vector<MoveStudy>& moves) {
  ReportSection learning{.id = "ilc", .title = "5. Iterative learning control (Fig 10–12)"};
  for (const MoveStudy& m : moves) {
    if (m.learning.empty()) continue;
    learning.tables.push_back(ilc_table(spec, m));
    learning.figures.push_back(ilc_figure(m));
    learning.figures.push_back(residual_figure(m, true));
  }
  return learning;
}

}  // namespace takt::study
