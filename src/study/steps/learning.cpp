// Step 5: iterative learning control on the Bezier candidates the paper ran it on.
#include "../study_steps.hpp"
#include "takt/profile/bezier_profile.hpp"

namespace takt::study {
namespace {

constexpr int kLearnedUpToDegree = 5;  // the paper's ILC runs: cubic, quintic and quintic-cubic

// The paper's Bezier profiles (the designs where the move is not the paper's) of degree ≤ 5.
bool learns(const MoveStudy& m, const Candidate& c) {
  const BezierProfile* b = c.profile.bezier();
  if (!b) return false;
  const bool wanted = published(*m.move) ? c.origin == Origin::kPaper : c.origin == Origin::kDesign;
  return wanted && b->accel().degree() <= kLearnedUpToDegree && b->decel().degree() <= kLearnedUpToDegree;
}

}  // namespace

void learn(const StudySpec& spec, MoveStudy& m, const StudyProgress& progress) {
  for (std::size_t i = 0; i < m.candidates.size(); ++i) {
    const Candidate& c = m.candidates[i];
    if (!learns(m, c)) continue;
    progress("ilc " + m.move->name + ": " + c.name + ", " + std::to_string(spec.ilc.iterations) +
             " iterations");
    IlcRun run = run_ilc(c.profile, m.robot, spec.ilc);
    SimulationResult sim = simulate_command(run.input, c.metrics.travel_time, m.robot, true);
    m.learning.push_back({.candidate = i, .run = std::move(run), .sim = std::move(sim)});
  }
}

}  // namespace takt::study
