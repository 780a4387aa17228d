#include "takt/design/bezier_design.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "takt/error.hpp"
#include "takt/math/bisection.hpp"
#include "takt/metrics/ramp_extrema.hpp"
#include "takt/metrics/rotary_acceleration.hpp"

namespace takt {
namespace {

// Ramp times span tc … 2.5·tc and the velocity floor is S/(2·2.5·tc) (Eq 7).
constexpr double kRampTimeSpan = kMaxRampTimeMultiple;
// Halvings of the velocity that brings a move-and-settle candidate within a rotation's limits (to
// 1e-6 of it).
constexpr int kSlowingHalvings = 20;
// A repaired ramp lands this far inside its limit, so that rounding leaves it feasible.
constexpr double kRepairMargin = 1e-12;

bool is_time_ratio(size_t index) {
  return index == 0 || index % 2 == 1;
}

void check_bounds(const RampDesignBounds& b, const std::string& field) {
  if (b.degree < BezierRamp::kMinDegree || b.degree > BezierRamp::kMaxDegree || b.degree % 2 == 0) {
    throw InputError(field + ".degree must be an odd integer from 3 to 15 (got " + std::to_string(b.degree) +
                     ")");
  }
  const auto n = size_t(b.degree - 2);
  if (b.ratio_min.size() != n || b.ratio_max.size() != n) {
    throw InputError(field + ".ratio_min and " + field + ".ratio_max must hold " + std::to_string(n) +
                     " numbers for degree " + std::to_string(b.degree));
  }
  for (size_t i = 0; i < n; ++i) {
    const double lo = b.ratio_min[i];
    const double hi = b.ratio_max[i];
    std::string at(1, '[');
    at += std::to_string(i);
    at += ']';
    const bool in_range = is_time_ratio(i) ? (lo > 0.0 && hi < 1.0) : (lo >= 0.0 && hi <= 1.0);
    if (!(lo <= hi)) {
      throw InputError(field + ".ratio_min" + at + " = " + format_number(lo) + " exceeds " + field +
                       ".ratio_max" + at + " = " + format_number(hi) + ": the bounds are empty");
    }
    if (!in_range) {
      throw InputError(field + ".ratio_min/ratio_max" + at + " must lie in " +
                       (is_time_ratio(i) ? "(0, 1) (a time ratio)" : "[0, 1] (a velocity ratio)"));
    }
  }
}

void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError(std::string(field) + " must be a finite number > 0 (got " + format_number(value) + ")");
  }
}

}  // namespace

RampDesignBounds default_ramp_bounds(int degree) {
  RampDesignBounds b{degree, {}, {}};
  if (degree == 3) {
    b.ratio_min = {3.0 / 8.0};
    b.ratio_max = {0.99};
  } else if (degree == 5) {
    b.ratio_min = {0.16, 0.24, 0.16};
    b.ratio_max = {0.44, 0.66, 0.44};
  } else if (degree > 5) {
    for (size_t i = 0; i < size_t(degree - 2); ++i) {
      b.ratio_min.push_back(is_time_ratio(i) ? 0.02 : 0.0);
      b.ratio_max.push_back(is_time_ratio(i) ? 0.98 : 1.0);
    }
  }
  return b;
}

BezierDesignProblem::BezierDesignProblem(const DesignLimits& limits, RampDesignBounds accel,
                                         std::optional<RampDesignBounds> decel)
    : limits_(limits), accel_(std::move(accel)), decel_(std::move(decel)) {
  require_positive(limits_.distance, "distance");
  require_positive(limits_.velocity, "limits.velocity");
  require_positive(limits_.motor_time_constant, "limits.motor_time_constant");
  require_positive(limits_.acceleration, "limits.acceleration");
  require_positive(limits_.deceleration, "limits.deceleration");
  check_bounds(accel_, "accel");
  if (decel_) check_bounds(*decel_, "decel");
  const double v_floor = limits_.distance / (2.0 * kRampTimeSpan * limits_.motor_time_constant);
  if (v_floor > limits_.velocity) {
    throw InputError(
        "infeasible limits: covering distance " + format_number(limits_.distance) +
        " with ramps of at most 2.5·tc = " + format_number(kRampTimeSpan * limits_.motor_time_constant) +
        " s needs a velocity of at least " + format_number(v_floor) + " > limits.velocity " +
        format_number(limits_.velocity));
  }
}

std::size_t BezierDesignProblem::dimension() const {
  return 2 + accel_.ratio_min.size() + (decel_ ? 1 + decel_->ratio_min.size() : 0);
}

std::pair<std::vector<double>, std::vector<double>> BezierDesignProblem::bounds() const {
  const double tc = limits_.motor_time_constant;
  std::vector<double> lo = {tc, limits_.distance / (2.0 * kRampTimeSpan * tc)};
  std::vector<double> hi = {kRampTimeSpan * tc, limits_.velocity};
  lo.insert(lo.end(), accel_.ratio_min.begin(), accel_.ratio_min.end());
  hi.insert(hi.end(), accel_.ratio_max.begin(), accel_.ratio_max.end());
  if (decel_) {
    lo.push_back(tc);
    hi.push_back(kRampTimeSpan * tc);
    lo.insert(lo.end(), decel_->ratio_min.begin(), decel_->ratio_min.end());
    hi.insert(hi.end(), decel_->ratio_max.begin(), decel_->ratio_max.end());
  }
  return {lo, hi};
}

RampShape BezierDesignProblem::accel_shape(const std::vector<double>& x) const {
  const auto n = accel_.ratio_min.size();
  return {accel_.degree, x[0], std::vector<double>(x.begin() + 2, x.begin() + 2 + std::ptrdiff_t(n))};
}

std::optional<RampShape> BezierDesignProblem::decel_shape(const std::vector<double>& x) const {
  if (!decel_) return std::nullopt;
  const auto start = 2 + accel_.ratio_min.size();
  return RampShape{decel_->degree, x[start],
                   std::vector<double>(x.begin() + std::ptrdiff_t(start) + 1, x.end())};
}

BezierProfile BezierDesignProblem::profile(const std::vector<double>& x) const {
  return BezierProfile(limits_.distance, x[1], accel_shape(x), decel_shape(x));
}

void BezierDesignProblem::use_jerk_surface(JerkSurfaceModel model) {
  if (decel_)
    throw InputError("optimizer.jerk_model = \"response-surface\" needs a symmetric design (no [decel])");
  if (model.factors.size() != accel_.ratio_min.size() || model.surface.factors != int(model.factors.size())) {
    throw InputError("optimizer.jerk_model: the surface has " + std::to_string(model.surface.factors) +
                     " factors, the accel ramp " + std::to_string(accel_.ratio_min.size()) + " ratios");
  }
  jerk_surface_ = std::move(model);
}

double rotary_violation(const Profile& profile, const DesignLimits& limits) {
  if (!limits.rotary) return 0.0;
  const double peak = profile_peak_rotary_acceleration(profile, kRotaryCheckRate);
  return std::max(0.0, peak / std::min(limits.acceleration, limits.deceleration) - 1.0);
}

DesignEvaluation BezierDesignProblem::evaluate(const std::vector<double>& x) const {
  DesignEvaluation e = evaluate_shape(x);
  if (settling_ && e.feasible()) settling_->score_into(Profile(profile(x)), e);
  return e;
}

DesignEvaluation BezierDesignProblem::evaluate_shape(const std::vector<double>& x,
                                                     double* limit_share) const {
  DesignEvaluation e;
  const RampShape up_shape = accel_shape(x);
  const std::optional<RampShape> down_shape = decel_shape(x);
  const double velocity = x[1];
  const double ramp_times = up_shape.time + (down_shape ? down_shape->time : up_shape.time);
  e.travel_time = 0.5 * ramp_times + limits_.distance / velocity;
  const double overrun = (0.5 * ramp_times * velocity - limits_.distance) / limits_.distance;
  if (overrun > 0.0) e.violation += overrun;
  try {
    // Candidates need the ramps' figures only, not evaluation at a time.
    constexpr auto kFiguresOnly = BezierRamp::TimeTable::kSkip;
    const BezierRamp up(up_shape, velocity, "accel", kFiguresOnly);
    const std::optional<BezierRamp> decel =
        down_shape ? std::optional<BezierRamp>(std::in_place, *down_shape, velocity, "decel", kFiguresOnly)
                   : std::nullopt;
    const BezierRamp& down = decel ? *decel : up;
    const RampExtrema a = ramp_extrema(up);
    const RampExtrema d = decel ? ramp_extrema(down) : a;
    e.peak_jerk = std::max(a.max_abs_jerk, d.max_abs_jerk);
    // The decel ramp runs its shape backwards: its deceleration is the shape's acceleration.
    const double peak_accel = std::max(a.max_acceleration, -d.min_acceleration);
    const double peak_decel = std::max(d.max_acceleration, -a.min_acceleration);
    e.violation += std::max(0.0, peak_accel / limits_.acceleration - 1.0);
    e.violation += std::max(0.0, peak_decel / limits_.deceleration - 1.0);
    if (limit_share)
      *limit_share = std::max(peak_accel / limits_.acceleration, peak_decel / limits_.deceleration);
    if (jerk_surface_) {
      std::vector<double> z;
      for (size_t i = 0; i < jerk_surface_->factors.size(); ++i) {
        const CodedFactor& f = jerk_surface_->factors[i];
        z.push_back((up_shape.ratios[i] - f.centre) / f.half_range);
      }
      e.peak_jerk = velocity / (up_shape.time * up_shape.time) / jerk_surface_->reference *
                    jerk_surface_->surface.predict(z);
    }
    if (limits_.rotary) {
      // The centripetal part grows into the cruise, so each ramp is checked whole against its limit.
      const double up_rotary = ramp_peak_rotary_acceleration(up);
      const double down_rotary = decel ? ramp_peak_rotary_acceleration(down) : up_rotary;
      e.violation += std::max(0.0, up_rotary / limits_.acceleration - 1.0);
      e.violation += std::max(0.0, down_rotary / limits_.deceleration - 1.0);
    }
  } catch (const InputError&) {
    e.violation = kInvalidShape;
  }
  e.objectives = {e.travel_time, e.peak_jerk};
  return e;
}

std::vector<double> BezierDesignProblem::repaired(const std::vector<double>& x) const {
  // A move-and-settle design's valleys lie along the ramp times: stretching a ramp would carry a
  // candidate out of its valley, so its velocity falls instead.
  if (settling_) return slowed_within_limits(x);
  constexpr auto kFiguresOnly = BezierRamp::TimeTable::kSkip;
  const double velocity = x[1];
  const double upper_time = bounds().second[0];
  // How far a ramp's steepest acceleration and deceleration exceed what it meets: as the accel
  // ramp, or the decel ramp (its shape run backwards), or both for a symmetric design's one ramp.
  const auto stretch = [&](const RampShape& shape, bool meets_accel, bool meets_decel) {
    const RampExtrema e = ramp_extrema(BezierRamp(shape, velocity, "ramp", kFiguresOnly));
    double over = 0.0;
    if (meets_accel)
      over = std::max(
          {over, e.max_acceleration / limits_.acceleration, -e.min_acceleration / limits_.deceleration});
    if (meets_decel)
      over = std::max(
          {over, e.max_acceleration / limits_.deceleration, -e.min_acceleration / limits_.acceleration});
    return over;
  };
  std::vector<double> out = x;
  const auto stretch_time = [&](std::size_t at, double over) {
    if (over > 1.0) out[at] = std::min(upper_time, x[at] * over * (1.0 + kRepairMargin));
  };
  try {
    const std::optional<RampShape> down = decel_shape(x);
    stretch_time(0, stretch(accel_shape(x), true, !down));
    if (down) stretch_time(2 + accel_.ratio_min.size(), stretch(*down, false, true));
  } catch (const InputError&) {
    return x;
  }
  return out;
}

std::vector<double> BezierDesignProblem::slowed_within_limits(const std::vector<double>& x) const {
  const double lowest = bounds().first[1];
  const auto at = [&](double velocity) {
    std::vector<double> out = x;
    out[1] = velocity;
    return out;
  };
  const auto keeps_limits = [&](double velocity) { return evaluate_shape(at(velocity)).feasible(); };
  double share = 0.0;
  if (!(x[1] > lowest) || evaluate_shape(x, &share).feasible()) return x;
  // At fixed ramp times and shapes the accelerations scale with the velocity: the velocity that puts
  // the steeper ramp on its limit. A rotation's centripetal part grows faster: below that, bisection.
  const double scaled = share > 1.0 ? std::max(lowest, x[1] / share * (1.0 - kRepairMargin)) : x[1];
  if (keeps_limits(scaled)) return at(scaled);
  if (!keeps_limits(lowest)) return x;
  return at(bisect({lowest, scaled}, keeps_limits, kSlowingHalvings, 0.0).lo);
}

std::array<std::string, 2> BezierDesignProblem::objective_names() const {
  if (settling_) return settling_->names();
  return {"travel_time", "peak_jerk"};
}

}  // namespace takt
