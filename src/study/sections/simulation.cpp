// Section 4: the simulation of every profile (Table 6), the band energies (Table 7), the spectra.
#include <algorithm>
#include <cmath>

#include "../study_sections.hpp"

namespace takt::study {
namespace {

constexpr double kSpectrumHalfSpan = 4.0;  // Hz either side of the first mode in the spectrum figure

ReportTable simulation_table(const MoveStudy& m) {
  const StudyMove& move = *m.move;
  ReportTable t{
      .id = "simulation-" + move.name,
      .title = "Simulation of every profile, " + move.name +
               " move (Table 6 beside the paper's measured "
               "settling times; Table 7's bands of the residual vibration)",
      .note = "Settling time: the mean over " + std::to_string(m.robot.settling.repeats) +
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
               c.slip_factor, verdict_text(c.verdict)});
  }
  add_headings(t, move.unit());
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
      const Candidate* b = find(m, {Role::kPublished, row.degree});
      const Candidate* s = find(m, {Role::kMatchedSCurve, row.degree});
      if (!b || !s) continue;
      t.add_row({m.move->name, double(row.degree), b->input_narrow, s->input_narrow,
                 b->input_narrow / s->input_narrow, row.bezier, row.comparison, row.bezier / row.comparison});
    }
  }
  add_headings(t, "mm");
  return t;
}

ReportFigure spectrum_figure(const MoveStudy& m) {
  const StudyMove& move = *m.move;
  const double f0 = m.robot.modes.front().frequency;
  const double lo = std::max(0.0, f0 - kSpectrumHalfSpan), hi = f0 + kSpectrumHalfSpan;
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
               .x_range = std::pair{lo, hi}}};
  for (const auto& c : m.candidates) {
    FigureSeries s{.name = c.name, .style = c.origin == Origin::kPaper ? Style::kDashed : Style::kLines};
    const Spectrum& sp = c.residual_spectrum;
    for (std::size_t k = 0; k < sp.frequency.size(); ++k) {
      if (sp.frequency[k] >= f0 - kSpectrumHalfSpan && sp.frequency[k] <= hi && sp.energy[k] > 0.0)
        s.points.push_back({sp.frequency[k], sp.energy[k]});
    }
    f.series.push_back(std::move(s));
  }
  return f;
}

// The settling after ILC of candidate i, when it was learnt.
std::optional<double> learnt_settling(const MoveStudy& m, std::size_t i) {
  std::optional<double> after;
  for (const LearningRun& l : m.learning) {
    if (l.candidate == i) after = l.run.iterations.back().settling_time;
  }
  return after;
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
    for (std::size_t i = 0; i < m.candidates.size(); ++i) {
      const Candidate& c = m.candidates[i];
      f.categories.push_back(m.move->name + ": " + c.name);
      measured.points.push_back({ms(c.paper_settling)});
      model.points.push_back({ms(c.sim.settling_time)});
      learned.points.push_back({ms(learnt_settling(m, i))});
    }
  }
  f.series = {measured, model, learned};
  return f;
}

}  // namespace

ReportSection simulation_section(const StudySpec& spec, const std::vector<MoveStudy>& moves) {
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
  for (const MoveStudy& m : moves) {
    for (const FigureGroup& group : figure_groups(m))
      simulation.figures.push_back(residual_figure(m, false, group));
    simulation.tables.push_back(simulation_table(m));
    simulation.figures.push_back(spectrum_figure(m));
  }
  const ReportTable energy = band_energy_table(moves);
  if (!energy.rows.empty()) simulation.tables.push_back(energy);
  simulation.figures.push_back(settling_figure(moves));
  return simulation;
}

}  // namespace takt::study
