// The summary at the top: the recommendation per move, why it won, and where the model and the paper part.
#include <cmath>
#include <map>

#include "../study_sections.hpp"

namespace takt::study {
namespace {

constexpr double kModelAgreement = 0.25;  // a model settling within ±25 % of the measured one agrees

// The reason a verdict rules a candidate out, as the summary groups them.
std::string rejection(const Verdict& v) {
  switch (v.kind) {
    case Verdict::Kind::kSlipMargin:
      return "slip margin under the safety factor";
    case Verdict::Kind::kWaferSlips:
      return "the wafer slips";
    default:
      return "not settled in the window";
  }
}

// The eligible candidate other than the recommended one with the shortest move-and-settle.
const Candidate* runner_up(const MoveStudy& m) {
  const Candidate* best = nullptr;
  for (std::size_t i = 0; i < m.candidates.size(); ++i) {
    const Candidate& c = m.candidates[i];
    if (c.verdict.eligible() && m.recommended && i != *m.recommended &&
        (!best || *c.sim.move_and_settle() < *best->sim.move_and_settle()))
      best = &c;
  }
  return best;
}

std::string recommendation_text(const MoveStudy& m) {
  const Candidate& best = m.candidates[*m.recommended];
  std::string text =
      best.name + " settles in " + format_significant(*best.sim.settling_time * 1000.0, 3) + " ms";
  if (const Candidate* second = runner_up(m)) {
    text += " and finishes " +
            format_significant(*second->sim.move_and_settle() - *best.sim.move_and_settle(), 3) +
            " s before the runner-up, " + second->name + " (move-and-settle " +
            format_significant(*second->sim.move_and_settle(), 5) + " s)";
  }
  return text + ". ";
}

// Why a move's recommendation won: its lead over the runner-up, and what ruled the others out.
std::string why(const MoveStudy& m) {
  std::map<std::string, std::vector<std::string>> rejected;  // reason -> profiles
  std::size_t qualified = 0;
  for (const Candidate& c : m.candidates) {
    if (c.verdict.eligible()) {
      ++qualified;
    } else {
      rejected[rejection(c.verdict)].push_back(c.name);
    }
  }
  std::string text = m.move->name + ": " + (m.recommended ? recommendation_text(m) : "");
  text += std::to_string(qualified) + " of " + std::to_string(m.candidates.size()) + " profiles qualify";
  for (const auto& [reason, names] : rejected) {
    text += "; " + reason + ": ";
    for (std::size_t i = 0; i < names.size(); ++i) text += (i ? ", " : "") + names[i];
  }
  return text + ".";
}

// Where the model and the paper's measurements part: more than a quarter apart, or one settles within
// the window and the other does not.
std::string model_caveat(const MoveStudy& m) {
  std::string parts;
  for (const auto& c : m.candidates) {
    if (!c.paper_settling) continue;
    const double measured = *c.paper_settling;
    if (c.sim.settling_time && std::fabs(*c.sim.settling_time - measured) <= kModelAgreement * measured)
      continue;
    if (!c.sim.settling_time && measured > m.robot.settling.window) continue;  // both outlast the window
    parts += (parts.empty() ? "" : "; ") + c.name + " (measured " + format_significant(measured * 1000.0, 3) +
             " ms, model " +
             (c.sim.settling_time ? format_significant(*c.sim.settling_time * 1000.0, 3) + " ms"
                                  : std::string("not settled")) +
             ")";
  }
  if (parts.empty()) return {};
  return "Where the model and the paper's measurements part, " + m.move->name + " move: " + parts +
         ". The recommendation is the model's; docs/robot-model.md says which parameters of the robot are "
         "known and which were chosen.";
}

// How far the paper's quintic exceeds its own limit when computed exactly.
std::string quintic_excess(const MoveStudy& m) {
  const Candidate* q = find(m, {Role::kPublished, 5});
  if (m.move->paper == PaperMove::kNone || !q) return {};
  const double peak = m.move->rotary() ? q->peak_slip_acceleration : q->metrics.peak_acceleration;
  const double limit = m.move->rotary() ? paper::kRotationSlipLimit : paper::kLinearSlipLimit;
  return "The paper's quintic profile for the " + m.move->name + " move peaks at " +
         format_significant(peak, 5) + " " + m.move->unit() +
         "/s² when computed exactly: " + format_significant(percent_difference(peak, limit), 3) + " % " +
         (peak > limit ? "over" : "under") + " its own limit of " + format_significant(limit, 4) + " " +
         m.move->unit() + "/s².";
}

ReportTable recommendation_table(const std::vector<MoveStudy>& moves) {
  ReportTable t{.id = "summary", .title = "Recommended profile per move"};
  t.columns = {"move",
               "recommended profile",
               "travel time [s]",
               "settling time [ms]",
               "move-and-settle [s]",
               "slip margin (achieved safety factor)"};
  for (const MoveStudy& m : moves) {
    if (!m.recommended) {
      t.add_row({m.move->name, "none (no profile settles and keeps the wafer)", std::monostate{},
                 std::monostate{}, std::monostate{}, std::monostate{}});
      continue;
    }
    const Candidate& c = m.candidates[*m.recommended];
    t.add_row({m.move->name, c.name, c.metrics.travel_time, cell(*c.sim.settling_time * 1000.0),
               cell(c.sim.move_and_settle()), c.slip_factor});
  }
  return t;
}

}  // namespace

ReportSection summary_section(const StudySpec& spec, const std::vector<MoveStudy>& moves) {
  ReportSection summary{.id = "summary", .title = "Summary: which profile this robot should run"};
  summary.tables.push_back(recommendation_table(moves));
  summary.paragraphs.push_back(html_paragraph(
      "Recommended: the shortest move-and-settle (travel time + settling time on the simulated robot) among "
      "the "
      "profiles that settle within the window, whose simulated wafer does not slip, and that keep the slip "
      "safety factor of " +
      format_significant(spec.safety_factor, 3) + " against the real slip thresholds (friction μs = " +
      format_significant(spec.wafer.friction_coefficient, 3) +
      "). The tables below give every candidate's verdict."));
  for (const MoveStudy& m : moves) summary.paragraphs.push_back(html_paragraph(why(m)));
  for (const MoveStudy& m : moves) {
    const std::string caveat = model_caveat(m);
    if (!caveat.empty()) summary.paragraphs.push_back(html_paragraph(caveat));
  }
  for (const MoveStudy& m : moves) {
    const std::string excess = quintic_excess(m);
    if (!excess.empty()) summary.paragraphs.push_back(html_paragraph(excess));
  }
  return summary;
}

}  // namespace takt::study
