// Section 9: the robot model calibrated to the paper's Table 6, and whether any model of a family
// settles the quintic Bezier faster than the cubic, as the paper measured.
#include <algorithm>
#include <cmath>

#include "../study_sections.hpp"

namespace takt::study {
namespace {

// A fitted value within this share of its box's width from an edge is at the edge (the fit wants beyond).
constexpr double kEdgeShare = 1e-3;

std::string ms_text(double seconds) {
  return format_significant(1000.0 * seconds, 4) + " ms";
}

ReportTable fit_table(const CalibrationStudy& s) {
  ReportTable t{.id = "calibration-fit", .title = "The best fit to Table 6 within each family"};
  t.note =
      "A global search of the misfit over the family's box, then the calibration from its best point. Wald "
      "intervals from the Jacobian of the settling residuals (10 ms uncertainty each, scaled by the misfit); "
      "no interval: the settling times cannot pin the parameter (docs/calibration.md). A value at the box's "
      "edge is where the fit would go further.";
  t.columns = {"family",  "parameter", "value",        "std_error",
               "ci95_lo", "ci95_hi",   "identifiable", "at_box_edge"};
  t.headings = {"family",   "parameter", "value",        "std error",
                "95 % low", "95 % high", "identifiable", "at the box's edge"};
  for (const FamilyCalibration& f : s.families) {
    for (std::size_t i = 0; i < f.fit.parameters.size(); ++i) {
      const FittedParameter& p = f.fit.parameters[i];
      const FamilyBox& b = f.box[i];
      const bool edge = std::abs(p.value - b.lo) <= kEdgeShare * (b.hi - b.lo) ||
                        std::abs(p.value - b.hi) <= kEdgeShare * (b.hi - b.lo);
      t.add_row({f.name, p.name, p.value, cell(p.std_error), p.ci95 ? TableCell(p.ci95->first) : TableCell{},
                 p.ci95 ? TableCell(p.ci95->second) : TableCell{}, p.identifiable ? "yes" : "no",
                 edge ? "yes" : "no"});
    }
  }
  return t;
}

ReportTable residual_table(const CalibrationStudy& s) {
  ReportTable t{.id = "calibration-residuals", .title = "Table 6 against each family's best fit"};
  t.columns = {"family", "profile", "paper_settling_time", "fitted_settling_time", "difference"};
  t.headings = {"family", "profile", "paper, measured [s]", "fitted model [s]", "difference [s]"};
  for (const FamilyCalibration& f : s.families) {
    for (std::size_t i = 0; i < s.profiles.size(); ++i) {
      const auto& predicted = f.fit.runs[i].predicted_settling;
      const double measured = *s.profiles[i]->paper_settling;
      t.add_row({f.name, s.profiles[i]->name, measured, cell(predicted),
                 predicted ? TableCell(*predicted - measured) : TableCell{}});
    }
  }
  return t;
}

std::string box_text(const std::vector<FamilyBox>& box) {
  std::string text;
  for (const FamilyBox& b : box) {
    if (!text.empty()) text += ", ";
    text += b.parameter + " " + format_significant(b.lo, 3) + "…" + format_significant(b.hi, 3);
  }
  return text;
}

ReportTable ordering_table(const CalibrationStudy& s) {
  const Candidate& cubic = *s.profiles[s.cubic];
  const Candidate& quintic = *s.profiles[s.quintic];
  ReportTable t{
      .id = "calibration-ordering",
      .title = "Can the family settle the quintic faster than the cubic? A global search over its box"};
  t.note =
      "SaDE over the box (log scale where the range spans decades), minimising the quintic's settling time "
      "less the cubic's by the settling model, the cubic held within " +
      ms_text(s.families.empty() ? 0.0 : s.families.front().cubic_tolerance) + " of its measured " +
      ms_text(*cubic.paper_settling) +
      " (so that a residual too small to leave the band does not count); "
      "the paper measured the quintic at " +
      ms_text(*quintic.paper_settling) + ".";
  t.columns = {"family",           "box",       "evaluations", "least_gap", "cubic_settling",
               "quintic_settling", "reproduces"};
  t.headings = {"family",          "box",
                "evaluations",     "least quintic − cubic [s]",
                "cubic there [s]", "quintic there [s]",
                "paper's ordering"};
  for (const FamilyCalibration& f : s.families) {
    t.add_row({f.name, box_text(f.box), double(f.evaluations),
               std::isfinite(f.best_gap) ? TableCell(f.best_gap) : TableCell{},
               cell(f.best_settling[s.cubic]), cell(f.best_settling[s.quintic]),
               f.reproduces ? "yes" : "no"});
  }
  return t;
}

ReportFigure settling_bars(const CalibrationStudy& s) {
  ReportFigure f{.id = "calibration-settling",
                 .title = "Table 6 and the best fit of each family",
                 .caption =
                     "Settling time to ±50 µm: the paper's measurements and each family's best fit "
                     "(no bar: not settled within the window).",
                 .bars = true,
                 .bar_label = "settling time [ms]"};
  FigureSeries paper{.name = "paper (measured)"};
  for (const Candidate* c : s.profiles) {
    f.categories.push_back(c->name);
    paper.points.push_back({1000.0 * *c->paper_settling});
  }
  f.series.push_back(paper);
  for (const FamilyCalibration& family : s.families) {
    FigureSeries fitted{.name = family.name};
    for (const RunFit& r : family.fit.runs) {
      fitted.points.push_back({r.predicted_settling ? 1000.0 * *r.predicted_settling : std::nan("")});
    }
    f.series.push_back(fitted);
  }
  return f;
}

// The plain answer: which families can order the quintic before the cubic, and how well each fits.
std::string verdict(const CalibrationStudy& s) {
  std::vector<std::string> yes, no;
  double least = INFINITY, most = -INFINITY;
  for (const FamilyCalibration& f : s.families) {
    (f.reproduces ? yes : no).push_back(f.name);
    if (!f.reproduces) least = std::min(least, f.best_gap), most = std::max(most, f.best_gap);
  }
  const auto joined = [](const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& n : names) text += (text.empty() ? "" : "; ") + n;
    return text;
  };
  std::string text;
  if (!no.empty()) {
    text +=
        "No parameter set in the box of " + joined(no) +
        " settles the quintic faster than a cubic that settles as measured: the least difference the search "
        "finds is " +
        (std::isfinite(least) ? "+" + ms_text(least) + (most > least ? " to +" + ms_text(most) : "")
                              : "undefined (they do not both settle)") +
        ". ";
  }
  text += yes.empty()
              ? "None of the families tried reproduces the paper's ordering."
              : "The paper's ordering is reproduced by " + joined(yes) + " (the last table gives where).";
  for (const FamilyCalibration& f : s.families) {
    double sum = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < s.profiles.size(); ++i) {
      const auto& t = f.fit.runs[i].predicted_settling;
      const double miss = t ? std::abs(*t - *s.profiles[i]->paper_settling) : INFINITY;
      sum += miss * miss;
      worst = std::max(worst, miss);
    }
    text += " The best fit of " + f.name + " misses Table 6 by " +
            (std::isfinite(worst) ? ms_text(std::sqrt(sum / double(s.profiles.size()))) + " rms, " +
                                        ms_text(worst) + " at worst."
                                  : "more than the window.");
  }
  return text;
}

// What the torque-driven family is, with its box's largest inertia ratio; empty without that family.
std::string torque_family_text(const CalibrationStudy& s) {
  for (const FamilyCalibration& f : s.families) {
    for (const FamilyBox& b : f.box) {
      if (b.parameter != "mode.inertia_ratio") continue;
      return "The family “" + f.name + "” puts the mode behind a compliant transmission: the arm, of up to " +
             format_number(b.hi) +
             " motor inertias, on a spring and damper, so that the motor torque drives the mode and the mode "
             "pushes back on the motor (docs/robot-model.md). With an inertia ratio of 0 it is the first "
             "family; the mode's frequency stays the one the impact test measures with the axis held.";
    }
  }
  return "";
}

}  // namespace

ReportSection calibration_section(const CalibrationStudy& s) {
  ReportSection sec{.id = "calibration", .title = "9. The model calibrated to the paper's Table 6"};
  sec.paragraphs.push_back(html_paragraph(
      "takt calibrate (docs/calibration.md) fitted to the paper's data: the settling times of Table 6 and "
      "§4.2 "
      "(" +
      std::to_string(s.profiles.size()) +
      " profiles, means of 10 runs, taken with 10 ms uncertainty) and "
      "its impact test (Fig 6), which pins the mode's frequency at 12.1 Hz; the paper gives no damping and "
      "no "
      "impact record to fit, so the damping is free. The robot is watched for at least 1.5 s, as the "
      "S-curves "
      "settle in 811–917 ms. Settling times enter through the settling model's envelope (a smooth stand-in "
      "for "
      "the last band crossing), so a fit to them alone carries up to half a period (41 ms) of bias."));
  sec.paragraphs.push_back(html_paragraph(verdict(s)));
  if (const std::string torque = torque_family_text(s); !torque.empty())
    sec.paragraphs.push_back(html_paragraph(torque));
  sec.tables = {fit_table(s), residual_table(s), ordering_table(s)};
  sec.figures = {settling_bars(s)};
  return sec;
}

}  // namespace takt::study
