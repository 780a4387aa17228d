#include "move_design_problem.hpp"

#include <algorithm>
#include <cmath>

#include "takt/design/move_scaling.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

// The lower end of every share: a limit below 2 % of the drive's is never part of a fastest move.
constexpr double kLowestAxisShare = 0.02;
constexpr std::size_t kShares = 5;

MotionLimits shared(const MotionLimits& drive, const double* share) {
  return {share[0] * drive.velocity, share[1] * drive.acceleration, share[2] * drive.deceleration,
          share[3] * drive.jerk, share[4] * drive.decel_jerk};
}

}  // namespace

MoveSpec time_optimal_move(const MoveDesignSpec& spec, const PerAxis<MotionLimits>& limits,
                           const PerAxis<double>& offsets, Sync sync) {
  MoveSpec move{spec.start, spec.target, sync, spec.wafer, {}};
  for (const Axis a : kAllAxes) {
    if (!spec.drive[a]) continue;
    const double distance = std::abs(spec.target[a] - spec.start[a]);
    move.axes[a] = AxisSpec{Profile(ProfileKind::kTimeOptimal, time_optimal_profile(distance, limits[a])),
                            limits[a], offsets[a]};
  }
  return move;
}

MoveDesignProblem::MoveDesignProblem(const MoveDesignSpec& spec) : spec_(spec) {
  for (const Axis a : kAllAxes) {
    if (spec.drive[a]) moving_.push_back(a);
  }
}

std::size_t MoveDesignProblem::dimension() const {
  return moving_.size() * kShares + (moving_.size() > 1 ? moving_.size() : 0);
}

std::pair<std::vector<double>, std::vector<double>> MoveDesignProblem::bounds() const {
  std::vector<double> lo(dimension(), kLowestAxisShare);
  std::vector<double> hi(dimension(), 1.0);
  for (std::size_t i = moving_.size() * kShares; i < dimension(); ++i) lo[i] = 0.0;
  return {lo, hi};
}

MoveDesignProblem::Scaled MoveDesignProblem::scaled(const std::vector<double>& x) const {
  Scaled out;
  double floor = 0.0;
  for (std::size_t i = 0; i < moving_.size(); ++i) {
    const Axis a = moving_[i];
    out.limits[a] = shared(*spec_.drive[a], &x[i * kShares]);
    floor = std::max(floor, drive_scale(out.limits[a], *spec_.drive[a]));
  }
  MoveSpec move = time_optimal_move(spec_, out.limits, {}, Sync::kNone);
  if (moving_.size() > 1) {
    double summed = 0.0;
    for (const Axis a : moving_) summed += move.axes[a]->profile.duration();
    double earliest = summed;
    for (std::size_t i = 0; i < moving_.size(); ++i) {
      out.offsets[moving_[i]] = x[moving_.size() * kShares + i] * summed;
      earliest = std::min(earliest, out.offsets[moving_[i]]);
    }
    for (const Axis a : moving_) move.axes[a]->offset = out.offsets[a] -= earliest;
  }
  const Move unscaled(move);
  out.scale = slip_scale(unscaled, floor);
  out.unscaled_time = unscaled.duration();
  return out;
}

MoveSpec MoveDesignProblem::candidate(const std::vector<double>& x) const {
  Scaled s = scaled(x);
  for (const Axis a : moving_) {
    s.limits[a] = time_scaled_limits(s.limits[a], s.scale);
    s.offsets[a] *= s.scale;
  }
  return time_optimal_move(spec_, s.limits, s.offsets, Sync::kNone);
}

// The hot path: the travel time of the move run k times slower is k times the unscaled one.
double MoveDesignProblem::travel_time(const std::vector<double>& x) const {
  const Scaled s = scaled(x);
  return s.unscaled_time * s.scale;
}

std::vector<double> MoveDesignProblem::variables_of(const MoveSpec& move) const {
  std::vector<double> x(dimension(), 0.0);
  double summed = 0.0;
  for (std::size_t i = 0; i < moving_.size(); ++i) {
    const Axis a = moving_[i];
    const MotionLimits& l = *move.axes[a]->limits;
    const MotionLimits& d = *spec_.drive[a];
    const double shares[kShares] = {l.velocity / d.velocity, l.acceleration / d.acceleration,
                                    l.deceleration / d.deceleration, l.jerk / d.jerk,
                                    l.decel_jerk / d.decel_jerk};
    for (std::size_t k = 0; k < kShares; ++k)
      x[i * kShares + k] = std::clamp(shares[k], kLowestAxisShare, 1.0);
    summed += move.axes[a]->profile.duration();
  }
  if (moving_.size() > 1) {
    for (std::size_t i = 0; i < moving_.size(); ++i)
      x[moving_.size() * kShares + i] = std::clamp(move.axes[moving_[i]]->offset / summed, 0.0, 1.0);
  }
  return x;
}

}  // namespace takt
