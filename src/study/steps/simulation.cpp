// Step 4: every candidate on the simulated robot, and the verdicts that pick the recommendation.
#include <algorithm>
#include <cmath>
#include <optional>

#include "../study_steps.hpp"
#include "takt/profile/sampling.hpp"

namespace takt::study {
namespace {

constexpr double kSlipTolerance = 1e-6;       // relative: a design on its limit meets it
constexpr double kWaferSlipTolerance = 1e-3;  // [mm]: less than this on the end effector is no slip
// Candidates whose move-and-settle is within this share of the fastest are tied (docs/study.md).
constexpr double kTieShare = 0.005;

// What the laser reads after the move in each noisy repeat: the records the paper windows and
// concatenates (§3.3).
std::vector<std::vector<double>> measured_records(const SimulationResult& sim, const RobotModel& robot) {
  std::vector<std::vector<double>> records(std::size_t(std::max(1, robot.settling.repeats)));
  for (std::size_t r = 0; r < records.size(); ++r) {
    for (std::size_t k = 0; k < sim.timeseries.size(); ++k) {
      if (sim.timeseries[k].t < sim.travel_time) continue;
      records[r].push_back(sim.timeseries[k].tip +
                           robot.sensor_noise * laser_noise(robot.settling.seed, int(r), (long long)k));
    }
  }
  return records;
}

void measure_spectra(Candidate& c, const RobotModel& robot) {
  c.residual_spectrum = energy_spectrum(measured_records(c.sim, robot), robot.rate,
                                        {.hann = true, .resolution = kSpectrumResolution});
  c.residual_wide = band_energy(c.residual_spectrum, kWideBand[0], kWideBand[1]);
  c.residual_narrow = band_energy(c.residual_spectrum, kNarrowBand[0], kNarrowBand[1]);
  std::vector<double> velocity;
  for (const Sample& s : sample(c.profile, kInputRate)) velocity.push_back(s.state.velocity);
  const Spectrum input =
      energy_spectrum({velocity}, kInputRate, {.hann = false, .resolution = kSpectrumResolution});
  c.input_narrow = band_energy(input, kNarrowBand[0], kNarrowBand[1]);
}

Verdict judge(const Candidate& c, double safety_factor) {
  if (c.slip_factor < safety_factor * (1.0 - kSlipTolerance))
    return {.kind = Verdict::Kind::kSlipMargin, .value = c.slip_factor, .required = safety_factor};
  if (c.sim.wafer_slip > kWaferSlipTolerance)
    return {.kind = Verdict::Kind::kWaferSlips, .value = c.sim.wafer_slip};
  if (!c.sim.settling_time) return {.kind = Verdict::Kind::kNotSettled};
  return {.kind = Verdict::Kind::kEligible};
}

}  // namespace

void simulate_candidates(MoveStudy& m, const StudyProgress& progress) {
  progress("simulate " + m.move->name + ": " + std::to_string(m.candidates.size()) + " profiles × " +
           std::to_string(m.robot.settling.repeats) + " noisy repeats");
  for (Candidate& c : m.candidates) {
    c.sim = simulate(c.profile, m.robot, true);
    measure_spectra(c, m.robot);
  }
}

void recommend(const StudySpec& spec, MoveStudy& m) {
  std::optional<double> fastest;
  for (Candidate& c : m.candidates) {
    c.verdict = judge(c, spec.safety_factor);
    if (c.verdict.eligible()) fastest = std::min(fastest.value_or(INFINITY), *c.sim.move_and_settle());
  }
  if (!fastest) return;
  // The tie rule: of the candidates within kTieShare of the fastest, the smoothest (least peak jerk),
  // then the faster; so that a last-bit difference between two machines' searches never flips it.
  const auto before = [](const Candidate& a, const Candidate& b) {
    if (a.metrics.peak_jerk != b.metrics.peak_jerk) return a.metrics.peak_jerk < b.metrics.peak_jerk;
    return *a.sim.move_and_settle() < *b.sim.move_and_settle();
  };
  for (std::size_t i = 0; i < m.candidates.size(); ++i) {
    const Candidate& c = m.candidates[i];
    if (!c.verdict.eligible() || *c.sim.move_and_settle() > (1.0 + kTieShare) * *fastest) continue;
    if (!m.recommended || before(c, m.candidates[*m.recommended])) m.recommended = i;
  }
  m.candidates[*m.recommended].verdict.kind = Verdict::Kind::kRecommended;
}

}  // namespace takt::study
