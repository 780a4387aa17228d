// Section 6: the response surface of the quintic peak jerk beside the paper's Tables 1–4.
#include <algorithm>
#include <cmath>

#include "../study_sections.hpp"

namespace takt::study {
namespace {

ReportTable experiment_table(const ResponseSurfaceStudy& rsm) {
  ReportTable t1{.id = "rsm-table1", .title = "Table 1: the experiment, the paper's responses and takt's"};
  t1.columns = {"run",
                "z1",
                "z2",
                "z3",
                "x3",
                "x4",
                "x5",
                "paper_response",
                "grid_peak_jerk",
                "difference",
                "exact_peak_jerk"};
  for (std::size_t i = 0; i < rsm.runs.size(); ++i) {
    const auto& r = rsm.runs[i];
    std::optional<double> printed;
    for (const auto& p : paper::kTable1) {
      if (std::equal(p.z.begin(), p.z.end(), r.coded.begin(), r.coded.end())) printed = p.response;
    }
    t1.add_row({double(i + 1), r.coded[0], r.coded[1], r.coded[2], r.ratios[0], r.ratios[1], r.ratios[2],
                cell(printed), r.grid_peak_jerk,
                printed ? TableCell(r.grid_peak_jerk - *printed) : TableCell{}, r.exact_peak_jerk});
  }
  add_headings(t1, "mm");
  return t1;
}

ReportTable determination_table(const ResponseSurfaceStudy& rsm) {
  ReportTable t2{.id = "rsm-table2", .title = "Table 2: coefficients of determination [%]"};
  t2.note = "Pooled terms: ";
  for (const auto& d : rsm.pooled.dropped) t2.note += d + " ";
  t2.columns = {"model",    "r2",           "adj_r2",        "pred_r2",
                "paper_r2", "paper_adj_r2", "paper_pred_r2", "largest_difference"};
  const auto fit_row = [&](const char* name, const ResponseSurface& fit, const std::array<double, 3>& p) {
    const std::array<double, 3> ours = {100 * fit.r2, 100 * fit.adj_r2, 100 * fit.pred_r2};
    double largest = 0.0;
    for (std::size_t i = 0; i < 3; ++i) largest = std::max(largest, std::fabs(ours[i] - p[i]));
    t2.add_row({name, ours[0], ours[1], ours[2], p[0], p[1], p[2], largest});
  };
  fit_row("initial (full quadratic)", rsm.full, paper::kInitialFit);
  fit_row("final (pooled)", rsm.pooled, paper::kFinalFit);
  add_headings(t2, "mm");
  return t2;
}

ReportTable anova_table(std::string id, std::string title, const ResponseSurface& s,
                        const std::vector<paper::AnovaRow>& published_rows) {
  ReportTable t{.id = std::move(id), .title = std::move(title)};
  t.columns = {"term", "df",           "adj_ss",  "adj_ms",  "f",
               "p",    "paper_adj_ss", "paper_f", "paper_p", "f_difference"};
  for (const AnovaRow& r : s.anova) {
    const paper::AnovaRow* p = nullptr;
    for (const auto& row : published_rows) {
      if (row.term == r.term) p = &row;
    }
    t.add_row({r.term, double(r.df), r.adj_ss, r.adj_ms, cell(r.f), cell(r.p),
               p ? TableCell(p->adj_ss) : TableCell{}, p ? cell(p->f) : TableCell{},
               p ? cell(p->p) : TableCell{},
               p && p->f && std::isfinite(r.f) ? TableCell(r.f - *p->f) : TableCell{}});
  }
  add_headings(t, "mm");
  return t;
}

}  // namespace

ReportSection response_surface_section(const ResponseSurfaceStudy& rsm) {
  ReportSection s{.id = "rsm", .title = "6. Response surface of the quintic peak jerk (Tables 1–4)"};
  s.paragraphs.push_back(html_paragraph(
      "The paper's central composite experiment (3 factors, α = 1.4, 6 centre runs) on the quintic ramp at "
      "x1 = 1 s, x2 = 650 mm/s: the response is the largest |jerk| on the grid u = 0, 0.01, …, 1 (as the "
      "paper "
      "computed it), beside the exact peak found from the roots of the jerk's derivative. The models are "
      "fitted "
      "to the grid responses."));
  ReportTable coefficients{.id = "rsm-coefficients", .title = "Coefficients of the final model (Eq 10)"};
  coefficients.columns = {"term", "coefficient"};
  for (std::size_t i = 0; i < rsm.pooled.terms.size(); ++i)
    coefficients.add_row({rsm.pooled.terms[i].name(), rsm.pooled.coefficients[i]});
  add_headings(coefficients, "mm");
  s.tables = {experiment_table(rsm), determination_table(rsm),
              anova_table("rsm-table3", "Table 3: ANOVA of the initial model", rsm.full, paper::table3()),
              anova_table("rsm-table4", "Table 4: ANOVA of the final model", rsm.pooled, paper::table4()),
              coefficients};
  return s;
}

}  // namespace takt::study
