#include "takt/study/study.hpp"

#include <chrono>

#include "study_output.hpp"
#include "study_sections.hpp"
#include "study_steps.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

using namespace study;

// One move's steps. Candidates are added in the order the tables list them (the paper's profiles and
// designs, the asymmetric designs, the comparators, the move-and-settle designs); the steps that
// evaluate every candidate come after.
MoveStudy study_move(const StudySpec& spec, const StudyMove& move, const StudyProgress& progress) {
  try {
    MoveStudy m = start_move(spec, move);
    add_designs(spec, m, progress);
    add_asymmetric_designs(spec, m, progress);
    add_comparators(spec, m, progress);
    add_settle_designs(spec, m, progress);
    add_shaped_settle_designs(spec, m, progress);
    simulate_candidates(m, progress);
    recommend(spec, m);
    learn(spec, m, progress);
    return m;
  } catch (const InputError& e) {
    throw InputError("move \"" + move.name + "\": " + e.what());
  }
}

}  // namespace

StudyResult run_study(const StudySpec& spec, const StudyProgress& progress_callback) {
  const auto start = std::chrono::steady_clock::now();
  const StudyProgress progress = [&](const std::string& line) {
    if (progress_callback) progress_callback(line);
  };
  std::vector<MoveStudy> moves;
  for (const StudyMove& move : spec.moves) moves.push_back(study_move(spec, move, progress));
  const ResponseSurfaceStudy rsm = run_response_surface(progress);
  const std::optional<CellStudy> cell = study_cell(spec, progress);
  const std::optional<CalibrationStudy> calibration = study_calibration(spec, moves, progress);

  StudyResult result;
  Report& report = result.report;
  report.title = spec.title;
  report.summary = summary_section(spec, moves);
  report.sections = {designs_section(spec, moves),  comparators_section(spec, moves),
                     slip_section(spec, moves),     simulation_section(spec, moves),
                     learning_section(spec, moves), response_surface_section(rsm),
                     settle_section(moves)};
  if (cell) report.sections.push_back(transfer_section(*cell));
  if (calibration) report.sections.push_back(calibration_section(*calibration));
  const double wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.summary_json = summary_json(spec, moves, cell, wall_time);
  result.summary_text = summary_text(moves, cell);
  report.extra_files = {{"summary.json", result.summary_json}};
  return result;
}

}  // namespace takt
