#include "move_study.hpp"

#include "takt/report/table.hpp"

namespace takt::study {

std::string_view to_string(Origin origin) {
  return name_of(kOrigins, origin);
}

std::string verdict_text(const Verdict& verdict) {
  switch (verdict.kind) {
    case Verdict::Kind::kSlipMargin:
      return "slip factor " + format_significant(verdict.value, 4) + " < " +
             format_significant(verdict.required, 4);
    case Verdict::Kind::kWaferSlips:
      return "the simulated wafer slips " + format_significant(verdict.value, 3) + " mm";
    case Verdict::Kind::kNotSettled:
      return "does not settle within the window";
    case Verdict::Kind::kEligible:
      return "eligible";
    case Verdict::Kind::kRecommended:
      return "recommended";
    case Verdict::Kind::kUnjudged:
      break;
  }
  return {};
}

const Candidate* find(const MoveStudy& m, const CandidateKey& key) {
  for (const auto& c : m.candidates) {
    if (c.key == key) return &c;
  }
  return nullptr;
}

const std::vector<paper::PublishedProfile>* published(const StudyMove& move) {
  if (move.paper == PaperMove::kLinear) return &paper::linear_profiles();
  if (move.paper == PaperMove::kRotation) return &paper::rotation_profiles();
  return nullptr;
}

std::string degree_name(int degree) {
  switch (degree) {
    case 3:
      return "cubic";
    case 5:
      return "quintic";
    case 7:
      return "septic";
    default:
      return "degree-" + std::to_string(degree);
  }
}

}  // namespace takt::study
