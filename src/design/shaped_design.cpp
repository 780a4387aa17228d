#include "takt/design/shaped_design.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "takt/error.hpp"
#include "takt/metrics/profile_metrics.hpp"

namespace takt {
namespace {

// What `any`'s selector picks, by its whole part.
constexpr std::array<std::optional<InputShaper::Kind>, 6> kSelectable = {
    std::nullopt,           InputShaper::Kind::kZv,      InputShaper::Kind::kZvd, InputShaper::Kind::kMzv,
    InputShaper::Kind::kEi, InputShaper::Kind::kImpulses};

std::optional<InputShaper::Kind> tuned_kind(ShaperFamily f) {
  switch (f) {
    case ShaperFamily::kZv:
      return InputShaper::Kind::kZv;
    case ShaperFamily::kZvd:
      return InputShaper::Kind::kZvd;
    case ShaperFamily::kMzv:
      return InputShaper::Kind::kMzv;
    case ShaperFamily::kEi:
      return InputShaper::Kind::kEi;
    default:
      return std::nullopt;
  }
}

std::size_t selector_index(InputShaper::Kind kind) {
  for (std::size_t i = 1; i < kSelectable.size(); ++i) {
    if (kSelectable[i] == kind) return i;
  }
  return 0;
}

}  // namespace

ShaperBox shaper_box(const RobotModel& robot, const std::optional<RobustRange>& robust, int impulses) {
  if (robot.modes.empty()) throw InputError("optimizer.shaper needs a robot with an arm mode to shape for");
  const ArmMode& mode = robot.modes.front();
  ShaperBox box{.frequency_lo = kShaperFrequencyLow * mode.frequency,
                .frequency_hi = kShaperFrequencyHigh * mode.frequency,
                .damping_lo = 0.0,
                .damping_hi = kShaperDampingHigh,
                .nominal_period = 1.0 / mode.frequency,
                .impulses = impulses};
  if (robust) {
    box.frequency_lo = robust->frequency_lo * mode.frequency;
    box.frequency_hi = robust->frequency_hi * mode.frequency;
    if (robust->damping) {
      box.damping_lo = robust->damping->first;
      box.damping_hi = robust->damping->second;
    }
  }
  return box;
}

ShapedDesignProblem::ShapedDesignProblem(std::shared_ptr<const DesignProblem> base, ShaperFamily family,
                                         const ShaperBox& box, const DesignLimits& limits,
                                         std::shared_ptr<const SettlingObjective> objective)
    : base_(std::move(base)), family_(family), box_(box), limits_(limits), objective_(std::move(objective)) {
  if (!objective_) throw InputError("optimizer.shaper needs optimizer.objective = \"move-and-settle\"");
  if (box_.impulses < 2 || box_.impulses > ShaperImpulses::kMaxCount)
    throw InputError("optimizer.impulses must be from 2 to 4");
}

std::size_t ShapedDesignProblem::tuned_offset() const {
  return base_->dimension() + (family_ == ShaperFamily::kAny ? 1 : 0);
}

bool ShapedDesignProblem::tunes_tolerance() const {
  return family_ == ShaperFamily::kEi || family_ == ShaperFamily::kAny;
}

std::size_t ShapedDesignProblem::tuned_count() const {
  if (!(family_ == ShaperFamily::kAny || tuned_kind(family_))) return 0;
  return tunes_tolerance() ? 3 : 2;
}

std::size_t ShapedDesignProblem::general_offset() const {
  return base_->dimension() + (family_ == ShaperFamily::kAny ? 1 + tuned_count() : 0);
}

std::size_t ShapedDesignProblem::dimension() const {
  const auto general = std::size_t(2 * (box_.impulses - 1));
  switch (family_) {
    case ShaperFamily::kNone:
      return base_->dimension();
    case ShaperFamily::kImpulses:
      return base_->dimension() + general;
    case ShaperFamily::kAny:
      return base_->dimension() + 1 + tuned_count() + general;
    default:
      return base_->dimension() + tuned_count();
  }
}

std::pair<std::vector<double>, std::vector<double>> ShapedDesignProblem::bounds() const {
  auto [lo, hi] = base_->bounds();
  auto add = [&lo = lo, &hi = hi](double l, double h) {
    lo.push_back(l);
    hi.push_back(h);
  };
  if (family_ == ShaperFamily::kAny) add(0.0, double(kSelectable.size()));
  if (family_ == ShaperFamily::kAny || tuned_kind(family_)) {
    add(box_.frequency_lo, box_.frequency_hi);
    add(box_.damping_lo, box_.damping_hi);
    if (tunes_tolerance()) add(0.0, kEiToleranceHigh);
  }
  if (family_ == ShaperFamily::kAny || family_ == ShaperFamily::kImpulses) {
    for (int i = 1; i < box_.impulses; ++i)
      add(kImpulseSpacingLow * box_.nominal_period, kImpulseSpacingHigh * box_.nominal_period);
    for (int i = 1; i < box_.impulses; ++i) add(kImpulseAmplitudeLow, kImpulseAmplitudeHigh);
  }
  return {lo, hi};
}

std::vector<double> ShapedDesignProblem::base_part(const std::vector<double>& x) const {
  return {x.begin(), x.begin() + std::ptrdiff_t(base_->dimension())};
}

InputShaper ShapedDesignProblem::tuned(InputShaper::Kind kind, const double* v) const {
  InputShaper s;
  s.kind = kind;
  s.frequency = v[0];
  s.damping = v[1];
  if (tunes_tolerance()) s.tolerance = v[2];
  return s;
}

// Spacings v[0 … n−2], then the amplitudes of impulses 2 … n; the first takes what makes them sum to 1.
InputShaper ShapedDesignProblem::general(const double* v) const {
  const auto n = std::size_t(box_.impulses);
  std::vector<double> times(n, 0.0), amplitudes(n, 0.0);
  double rest = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    times[i] = times[i - 1] + v[i - 1];
    amplitudes[i] = v[n - 1 + i - 1];
    rest += amplitudes[i];
  }
  amplitudes[0] = 1.0 - rest;
  return impulse_shaper(times, amplitudes);
}

std::optional<InputShaper> ShapedDesignProblem::shaper(const std::vector<double>& x) const {
  std::optional<InputShaper::Kind> kind = tuned_kind(family_);
  if (family_ == ShaperFamily::kNone) return std::nullopt;
  if (family_ == ShaperFamily::kImpulses) kind = InputShaper::Kind::kImpulses;
  if (family_ == ShaperFamily::kAny) {
    const auto pick =
        std::size_t(std::clamp(std::floor(x[base_->dimension()]), 0.0, double(kSelectable.size() - 1)));
    kind = kSelectable[pick];
    if (!kind) return std::nullopt;
  }
  if (*kind == InputShaper::Kind::kImpulses) return general(x.data() + general_offset());
  return tuned(*kind, x.data() + tuned_offset());
}

Profile ShapedDesignProblem::candidate_profile(const std::vector<double>& x) const {
  Profile base = base_->candidate_profile(base_part(x));
  const std::optional<InputShaper> s = shaper(x);
  if (!s) return base;
  return Profile(ShapedProfile(std::make_shared<const Profile>(std::move(base)), *s));
}

std::optional<MotionLimits> ShapedDesignProblem::candidate_limits(const std::vector<double>& x) const {
  return base_->candidate_limits(base_part(x));
}

DesignEvaluation ShapedDesignProblem::evaluate(const std::vector<double>& x) const {
  DesignEvaluation e = base_->evaluate(base_part(x));
  if (!e.feasible()) return e;
  try {
    const Profile p = candidate_profile(x);
    const ProfileMetrics m = compute_metrics(p);
    e.travel_time = m.travel_time;
    e.peak_jerk = m.peak_jerk;
    if (p.shaped() && p.shaped()->impulses().has_negative()) {
      // A negative impulse can overshoot the base: the shaped peaks must keep the limits themselves.
      e.violation += std::max(0.0, m.peak_velocity / limits_.velocity - 1.0);
      e.violation += std::max(0.0, m.peak_acceleration / limits_.acceleration - 1.0);
      e.violation += std::max(0.0, m.peak_deceleration / limits_.deceleration - 1.0);
    }
    if (p.shaped()) e.violation += rotary_violation(p, limits_);
    e.objectives = {e.travel_time, e.peak_jerk};
    objective_->score_into(p, e);
  } catch (const InputError&) {
    e.violation = BezierDesignProblem::kInvalidShape;
  }
  return e;
}

std::optional<std::vector<double>> ShapedDesignProblem::encode(const std::vector<double>& base_x,
                                                               const std::optional<InputShaper>& s) const {
  const auto [lo, hi] = bounds();
  std::vector<double> x = base_x;
  x.resize(dimension());
  for (std::size_t i = base_x.size(); i < x.size(); ++i) x[i] = 0.5 * (lo[i] + hi[i]);
  const std::optional<InputShaper::Kind> kind = s ? std::optional(s->kind) : std::nullopt;
  const bool any = family_ == ShaperFamily::kAny;
  if (!kind) {
    if (family_ != ShaperFamily::kNone && !any) return std::nullopt;
    if (any) x[base_x.size()] = 0.5;
  } else if (*kind != InputShaper::Kind::kImpulses && (tuned_kind(family_) == kind || any)) {
    if (any) x[base_x.size()] = double(selector_index(*kind)) + 0.5;
    x[tuned_offset()] = s->frequency;
    x[tuned_offset() + 1] = s->damping;
    if (tunes_tolerance()) x[tuned_offset() + 2] = s->tolerance;
  } else if (family_ == ShaperFamily::kImpulses || any) {
    // Any sequence of at most n impulses: its spacings and later amplitudes, padded with the
    // shortest spacing and zero amplitudes.
    const ShaperImpulses imp = shaper_impulses(*s);
    if (imp.count > box_.impulses) return std::nullopt;
    if (any) x[base_x.size()] = double(selector_index(InputShaper::Kind::kImpulses)) + 0.5;
    const std::size_t g = general_offset(), n = std::size_t(box_.impulses);
    for (std::size_t i = 1; i < n; ++i) {
      const bool real = int(i) < imp.count;
      x[g + i - 1] = real ? imp.time[i] - imp.time[i - 1] : lo[g + i - 1];
      x[g + n - 1 + i - 1] = real ? imp.amplitude[i] : 0.0;
    }
  } else {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  return x;
}

std::vector<std::string> ShapedDesignProblem::shaper_variable_names() const {
  std::vector<std::string> names;
  if (family_ == ShaperFamily::kAny) names.emplace_back("shaper_kind");
  if (family_ == ShaperFamily::kAny || tuned_kind(family_)) {
    names.emplace_back("shaper_frequency");
    names.emplace_back("shaper_damping");
    if (tunes_tolerance()) names.emplace_back("shaper_tolerance");
  }
  if (family_ == ShaperFamily::kAny || family_ == ShaperFamily::kImpulses) {
    for (int i = 1; i < box_.impulses; ++i) names.push_back("impulse_spacing_" + std::to_string(i + 1));
    for (int i = 1; i < box_.impulses; ++i) names.push_back("impulse_amplitude_" + std::to_string(i + 1));
  }
  return names;
}

}  // namespace takt
