// Section 3: the slip thresholds (Eq 6, Eq 12–13, Table 8) and the asymmetric designs (Table 9).
#include "../study_sections.hpp"
#include "takt/profile/bezier_profile.hpp"

namespace takt::study {
namespace {

void add_rotation_limits(ReportTable& t, const std::vector<MoveStudy>& moves) {
  for (const MoveStudy& m : moves) {
    if (!m.move->rotary()) continue;
    std::optional<double> p;
    if (m.move->paper == PaperMove::kRotation) p = paper::kRotationSlipLimit;
    t.add_row({"μs·g/(SF·r), " + m.move->name, "rad/s²", m.limits.safe.acceleration, cell(p),
               p ? TableCell(percent_difference(m.limits.safe.acceleration, *p)) : TableCell{}});
  }
}

// The tilt thresholds are the wafer's, the same for every linear move: the first one's.
void add_tilt_thresholds(ReportTable& t, const std::vector<MoveStudy>& moves) {
  for (const MoveStudy& m : moves) {
    if (m.move->rotary()) continue;
    const SlipLimits& real = m.limits.real;
    t.add_row(
        {"a_s1 accelerating (Eq 12), no SF", "mm/s²", real.acceleration, std::monostate{}, std::monostate{}});
    t.add_row(
        {"a_s2 decelerating (Eq 13), no SF", "mm/s²", real.deceleration, std::monostate{}, std::monostate{}});
    t.add_row({"a_s1 − a_s2", "mm/s²", real.acceleration - real.deceleration, paper::kTiltThresholdDrop,
               percent_difference(real.acceleration - real.deceleration, paper::kTiltThresholdDrop)});
    t.add_row({"a_s1/SF (accel limit of the asymmetric design)", "mm/s²", m.limits.safe.acceleration,
               std::monostate{}, std::monostate{}});
    t.add_row({"a_s2/SF (decel limit of the asymmetric design)", "mm/s²", m.limits.safe.deceleration,
               std::monostate{}, std::monostate{}});
    return;
  }
}

ReportTable slip_table(const StudySpec& spec, const std::vector<MoveStudy>& moves) {
  const Wafer& w = spec.wafer;
  ReportTable t{
      .id = "slip-thresholds",
      .title = "Slip thresholds: Eq 6 and the tilted end effector of Eq 12–13 (Table 8)",
      .note = "μs = " + format_significant(w.friction_coefficient, 4) +
              ", SF = " + format_significant(spec.safety_factor, 4) + ", θ1 = " +
              format_significant(w.tilt_accel_deg, 4) + "°, θ2 = " + format_significant(w.tilt_decel_deg, 4) +
              "°, m = " + format_significant(w.mass, 4) + " kg, F_D = " + format_significant(w.drag, 4) +
              " N. The paper's figures: its results imply 1709 mm/s² and 2.591 rad/s²; §4.1 puts the "
              "decelerating threshold about 20 mm/s² below the accelerating one."};
  t.columns = {"quantity", "unit", "takt", "paper", "difference_percent"};
  const SlipLimits friction = friction_slip_limits(w.friction_coefficient, spec.safety_factor);
  t.add_row({"μs·g/SF (Eq 6)", "mm/s²", friction.acceleration, paper::kLinearSlipLimit,
             percent_difference(friction.acceleration, paper::kLinearSlipLimit)});
  add_rotation_limits(t, moves);
  add_tilt_thresholds(t, moves);
  add_headings(t, "mm");
  return t;
}

ReportTable asymmetric_table(const MoveStudy& m) {
  const StudyMove& move = *m.move;
  ReportTable t{
      .id = "asymmetric-" + move.name,
      .title = "Asymmetric designs beside the paper's Table 9 (" + move.name + ")",
      .note = "Limits: acceleration " + format_significant(m.limits.safe.acceleration, 6) +
              ", deceleration " + format_significant(m.limits.safe.deceleration, 6) + " " + move.unit() +
              "/s² (the tilt thresholds over SF). The paper's method keeps the accel design's knee and "
              "takes the decel ramp from the decel degree's front at the same velocity; joint "
              "optimization designs both ramps together."};
  t.columns = {"profile",           "accel_time",   "velocity",           "accel_ratios",
               "decel_time",        "decel_ratios", "travel_time",        "peak_acceleration",
               "peak_deceleration", "peak_jerk",    "printed_travel_time"};
  for (const auto& c : m.candidates) {
    const BezierProfile* b = c.profile.bezier();
    if (!b || b->symmetric()) continue;
    std::optional<double> printed;
    if (c.published) printed = c.published->printed_travel_time;
    t.add_row({c.name, b->accel().time(), b->velocity(), ratios_text(b->accel().ratios()), b->decel().time(),
               ratios_text(b->decel().ratios()), c.metrics.travel_time, c.metrics.peak_acceleration,
               c.metrics.peak_deceleration, c.metrics.peak_jerk, cell(printed)});
  }
  add_headings(t, move.unit());
  return t;
}

}  // namespace

ReportSection slip_section(const StudySpec& spec, const std::vector<MoveStudy>& moves) {
  ReportSection slip{.id = "slip",
                     .title = "3. Slip thresholds and the asymmetric design (Table 8, Table 9)"};
  slip.tables.push_back(slip_table(spec, moves));
  for (const MoveStudy& m : moves) {
    if (m.move->asymmetric) slip.tables.push_back(asymmetric_table(m));
  }
  return slip;
}

}  // namespace takt::study
