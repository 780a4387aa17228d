#include "takt/coordinated/path_stop.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <utility>

#include "takt/error.hpp"
#include "takt/physics/wafer_acceleration.hpp"
#include "takt/profile/piecewise_jerk_profile.hpp"

namespace takt {
namespace {

// The aggressivenesses searched: a grid from 1 down to a floor in steps of (1 − floor)/2^halvings —
// at the safety factor down to kSafeFloor (0.8/256 = 1/320 a step), at the plan's own least margin
// down to 0 (1/64 a step, 0 following the plan).
constexpr double kSafeFloor = 0.2;
constexpr int kSafeHalvings = 8;
constexpr int kAggressivenessHalvings = 6;
// The release: σ̇ is kept above −√(2·kReleaseShare·σ̈_max·σ), so that a jerk of that share of the
// largest the axes allow brings σ̇ to zero as σ reaches it (the rest is room for the path's curvature
// to change the axes' jerk during it).
constexpr double kReleaseShare = 0.8;
// The drive limits are kept to this share (rounding of the states); the slip margin exactly.
constexpr double kSlack = 1e-9;
// A comparison of squares decides one of roots or quotients when they differ by more than this share
// (far beyond the few roundings in either); nearer, the exact expression decides.
constexpr double kDecidedShare = 1e-9;
// The largest σ̈ [1/s²] where no moving axis' jerk limit bounds it: an instant where every axis is
// at a turning point (its velocity zero).
constexpr double kMaxRateJerk = 1e4;
// A stop lasts at most this many times the motion's remaining time (a bound on the ticks).
constexpr double kMaxStretch = 20.0;
// Ticks reserved beyond twice the motion's remaining time.
constexpr double kReservedTicks = 64.0;

double square(double x) {
  return x * x;
}
constexpr double kNoRateBound = std::numeric_limits<double>::infinity();

struct RateInterval {
  double lo = -kNoRateBound, hi = kNoRateBound;
  void keep(double a, double b) {
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  [[nodiscard]] bool empty() const { return !(lo <= hi); }
};

// The path's derivatives at τ: each axis' q, q′, q″, q‴ (its state at the motion's own rate).
using PathJet = PerAxis<State>;

PathJet jet_at(const Path& path, double tau) {
  PathJet q;
  for (const Axis a : kAllAxes) q[a] = path.axis_at(a, tau);
  return q;
}

// The path's jet read at increasing τ, as a stop reads it: each axis' segment and constant-jerk piece
// found by moving on from the last one, the states exactly Path::axis_at's (it answers the rest: a
// Bezier segment, the instants between segments, a τ that goes back).
class ForwardJet {
 public:
  explicit ForwardJet(const Path& path) : path_(path) {}

  PathJet at(double tau) {
    if (tau < last_) {
      for (const Axis a : kAllAxes) lanes_[a] = {};
    }
    last_ = tau;
    PathJet q;
    for (const Axis a : kAllAxes) q[a] = axis_at(a, tau);
    return q;
  }

 private:
  // An axis' running segment, as the reads need it: its constant-jerk form (none for a Bezier one)
  // and its end, looked up once a segment rather than once a read.
  struct Lane {
    std::size_t segment = 0;  // the segments started by the last read
    std::size_t piece = 0;
    const AxisMotion* motion = nullptr;
    const PiecewiseJerkProfile* profile = nullptr;
    double end = 0.0;  // start_time + the profile's duration
  };

  State axis_at(Axis a, double t) {
    const std::span<const AxisMotion> segments = path_.segments(a);
    Lane& lane = lanes_[a];
    if (lane.segment < segments.size() && !(segments[lane.segment].start_time > t)) {
      while (lane.segment < segments.size() && !(segments[lane.segment].start_time > t)) ++lane.segment;
      lane.piece = 0;
      lane.motion = &segments[lane.segment - 1];
      lane.profile = lane.motion->profile.piecewise();
      lane.end = lane.motion->start_time + lane.motion->profile.duration();
    }
    if (lane.segment == 0) return path_.axis_at(a, t);
    const AxisMotion& m = *lane.motion;
    const PiecewiseJerkProfile* p = lane.profile;
    const double local = t - m.start_time;
    if (p == nullptr || !(t < lane.end) || !(local > 0.0) || !(local < p->duration()))
      return path_.axis_at(a, t);
    const auto pieces = p->pieces();
    std::size_t& j = lane.piece;
    while (j + 1 < pieces.size() && !(local < pieces[j + 1].start)) ++j;
    const State s = advance(pieces[j].entry, local - pieces[j].start);
    return {m.start + m.scale * s.position, m.scale * s.velocity, m.scale * s.acceleration, m.scale * s.jerk};
  }

  const Path& path_;
  PerAxis<Lane> lanes_{};
  double last_ = -std::numeric_limits<double>::infinity();
};

// The axis' state when the path runs at rate σ with σ̇ and σ̈.
State axis_state(const State& q, double sigma, double rate, double jerk) {
  return {q.position, q.velocity * sigma, q.acceleration * square(sigma) + q.velocity * rate,
          q.jerk * sigma * square(sigma) + 3 * q.acceleration * sigma * rate + q.velocity * jerk};
}

// The planned motion's wafer acceleration at this point of the path (σ = 1).
WaferAcceleration planned_wafer(const PathJet& q) {
  const State &r = q[Axis::kR], &th = q[Axis::kTheta];
  return {r.acceleration - r.position * square(th.velocity),
          r.position * th.acceleration + 2 * r.velocity * th.velocity};
}

// The safety factor, or the planned motion's own margin at this point of the path when that is less.
double margin_at(const PathJet& q, const SlipCondition& w) {
  return std::min(w.safety_factor, slip_margin(w.friction_coefficient, w.gravity, q[Axis::kZ].acceleration,
                                               planned_wafer(q).magnitude()));
}

// The planned motion's margin at this point of the path, squared (0 where the wafer lifts, +∞ where
// it does not accelerate horizontally), to compare instants without a root or a quotient.
double squared_margin(const PathJet& q, const SlipCondition& w) {
  const double normal = w.gravity + q[Axis::kZ].acceleration;
  if (!(normal > 0.0)) return 0.0;
  const WaferAcceleration a = planned_wafer(q);
  const double demand = square(a.radial) + square(a.tangential);
  return demand == 0.0 ? kNoRateBound : square(w.friction_coefficient * normal) / demand;
}

// The σ̇ the axes' acceleration limits and the slip margin admit at rate σ: each acceleration
// q″σ² + q′σ̇ is linear in σ̇; the wafer's is σ²·A + σ̇·B against μ·(g + z̈)/margin, a quadratic.
RateInterval admissible_rate(const PathJet& q, const PerAxis<double>& inverse, const StopLimits& limits,
                             double sigma, const SlipCondition& w, double margin) {
  RateInterval out;
  for (const Axis a : kAllAxes) {
    if (inverse[a] == 0.0) continue;
    const MotionLimits& l = *limits[a];
    const double up = q[a].velocity > 0 ? l.acceleration : l.deceleration;  // the bound along its motion
    const double down = q[a].velocity > 0 ? l.deceleration : l.acceleration;
    const double base = q[a].acceleration * square(sigma);
    out.keep((up * (1 + kSlack) - base) * inverse[a], (-down * (1 + kSlack) - base) * inverse[a]);
  }
  const State &r = q[Axis::kR], &th = q[Axis::kTheta], &z = q[Axis::kZ];
  const std::array<double, 2> c{
      square(sigma) * (r.acceleration - r.position * square(th.velocity)),
      square(sigma) * (r.position * th.acceleration + 2 * r.velocity * th.velocity)};
  const std::array<double, 2> b{r.velocity, r.position * th.velocity};
  const double k = w.friction_coefficient / margin, normal = w.gravity + z.acceleration * square(sigma);
  // |c + σ̇·b|² ≤ k²·(normal + z′σ̇)²: α·σ̇² + 2β·σ̇ + γ ≤ 0.
  const double alpha = square(b[0]) + square(b[1]) - square(k * z.velocity);
  const double beta = c[0] * b[0] + c[1] * b[1] - square(k) * normal * z.velocity;
  const double gamma = square(c[0]) + square(c[1]) - square(k * normal);
  if (alpha > 0.0) {
    const double disc = square(beta) - alpha * gamma;
    if (disc < 0.0) return {1.0, -1.0};  // no σ̇ keeps the wafer
    const double root = std::sqrt(disc), over = 1.0 / alpha;
    out.keep((-beta - root) * over, (-beta + root) * over);
  } else if (gamma > 0.0) {
    return {1.0, -1.0};
  }
  return out;
}

// The σ̈ the axes' jerk limits admit at (σ, σ̇): each jerk q‴σ³ + 3q″σσ̇ + q′σ̈ is linear in σ̈.
RateInterval admissible_jerk(const PathJet& q, const PerAxis<double>& inverse, const StopLimits& limits,
                             double sigma, double rate) {
  RateInterval out;
  for (const Axis a : kAllAxes) {
    if (inverse[a] == 0.0) continue;
    const double j = std::max(limits[a]->jerk, limits[a]->decel_jerk) * (1 + kSlack);
    const double base = q[a].jerk * sigma * square(sigma) + 3 * q[a].acceleration * sigma * rate;
    out.keep((j - base) * inverse[a], (-j - base) * inverse[a]);
  }
  return out;
}

// The σ̈ the axes' jerk limits leave for the release, the path's own jerk aside (it fades as σ falls):
// the least j_max/|q′| over the moving axes.
double release_capacity(const PerAxis<double>& inverse, const StopLimits& limits) {
  double capacity = kMaxRateJerk;
  for (const Axis a : kAllAxes) {
    if (inverse[a] == 0.0) continue;
    capacity = std::min(capacity, std::max(limits[a]->jerk, limits[a]->decel_jerk) * std::abs(inverse[a]));
  }
  return capacity;
}

// 1/q′ of each axis that moves here and has limits, 0 for the others: the bounds above divide by it.
PerAxis<double> inverse_velocities(const PathJet& q, const StopLimits& limits) {
  PerAxis<double> out{};
  for (const Axis a : kAllAxes) {
    if (limits[a] && q[a].velocity != 0.0) out[a] = 1.0 / q[a].velocity;
  }
  return out;
}

bool within(const State& s, const MotionLimits& l) {
  const auto slack = [](double limit) { return limit * (1 + 2 * kSlack); };
  const bool speeding = s.acceleration * s.velocity > 0.0;
  return std::abs(s.velocity) <= slack(l.velocity) &&
         std::abs(s.acceleration) <= slack(speeding ? l.acceleration : l.deceleration) &&
         std::abs(s.jerk) <= slack(std::max(l.jerk, l.decel_jerk));
}

// Is μ(g + z̈)/|a| ≥ margin, exactly as slip_margin() decides it ("never below SF")? Far from the
// threshold its squares decide, without a root or a division; within kDecidedShare of it the exact
// formula does.
bool keeps_margin(const SlipCondition& w, double z_acceleration, const WaferAcceleration& a, double margin) {
  const double normal = w.gravity + z_acceleration;
  if (normal > 0.0 && margin > 0.0) {
    const double supply = square(w.friction_coefficient * normal);
    const double demand = square(margin) * (square(a.radial) + square(a.tangential));
    if (supply > demand * (1 + kDecidedShare)) return true;
    if (supply < demand * (1 - kDecidedShare)) return false;
  }
  return slip_margin(w.friction_coefficient, w.gravity, z_acceleration, a.magnitude()) >= margin;
}

// Does the tick starting at this point of the path, the path parameter in state `s` (τ − at, σ, σ̇
// and the tick's σ̈), keep every axis within its limits and the wafer at or above `margin`? What
// stop_figures() finds at the tick's start, checked as the stop is built.
bool tick_keeps(const PathJet& q, const State& s, const StopLimits& limits, const SlipCondition& w,
                double margin) {
  PerAxis<State> axes;
  for (const Axis a : kAllAxes) {
    axes[a] = axis_state(q[a], s.velocity, s.acceleration, s.jerk);
    if (limits[a] && !within(axes[a], *limits[a])) return false;
  }
  const MoveState m = move_state_of(axes);
  return keeps_margin(w, axes[Axis::kZ].acceleration, m.wafer, margin);
}

// The stop at one aggressiveness, or none when at some tick no σ̈ keeps the next state admissible
// or the state breaks a limit or the margin.
std::optional<PathStop> simulate(const std::shared_ptr<const Path>& path, double at, const StopLimits& limits,
                                 double step, double aggressiveness, double margin) {
  const double end = path->duration();
  const long long max_ticks = (long long)(kMaxStretch * std::max(end - at, step) / step) + 16;
  std::vector<PathStop::Tick> ticks;
  // The stop's ticks, about as many as the motion has left (the pages are the cost, not the copy).
  ticks.reserve(std::size_t(std::min<double>(double(max_ticks), 2.0 * (end - at) / step + kReservedTicks)));
  ForwardJet jet(*path);
  State s{0.0, 1.0, 0.0, 0.0};  // τ − at, σ, σ̇
  for (long long n = 0; n < max_ticks; ++n) {
    if (at + s.position >= end || s.velocity <= 0.0) break;
    const PathJet q = jet.at(at + s.position);
    const PerAxis<double> inverse = inverse_velocities(q, limits);
    const RateInterval rate = admissible_rate(q, inverse, limits, s.velocity, path->wafer(), margin);
    RateInterval jerk = admissible_jerk(q, inverse, limits, s.velocity, s.acceleration);
    jerk.keep(-kMaxRateJerk,
              kMaxRateJerk);  // bounded where no moving axis bounds it (all at a turning point)
    const double rate_slack = kSlack * std::max({1.0, std::abs(rate.lo), std::abs(rate.hi)});
    if (jerk.empty() || s.acceleration < rate.lo - rate_slack || s.acceleration > rate.hi + rate_slack) {
      return std::nullopt;
    }
    // The last phase: the jerk that brings σ̇ to 0 exactly as σ reaches 0, once it is due (σ̇²/(2σ)
    // reaching kReleaseShare·capacity, told from the squares where that is clear).
    const double capacity = release_capacity(inverse, limits);
    const double release_square = 2 * kReleaseShare * capacity * s.velocity;  // σ̇ at the release, squared
    const bool maybe_due =
        s.acceleration < 0.0 && square(s.acceleration) >= release_square * (1 - kDecidedShare);
    const double closing = maybe_due ? square(s.acceleration) / (2 * s.velocity) : 0.0;
    if (closing > 0.0 && closing >= kReleaseShare * capacity) {
      if (closing > jerk.hi) return std::nullopt;
      // In ticks of its own, so that every tick's start is checked and rows fall on them.
      s.jerk = closing;
      const double last = -s.acceleration / closing;
      for (double t = 0.0; t < last; t += step) {
        const State tick = advance(s, t);
        if (!tick_keeps(t == 0.0 ? q : jet.at(std::min(at + tick.position, end)), tick, limits, path->wafer(),
                        margin))
          return std::nullopt;
        ticks.push_back({tick, std::min(step, last - t)});
      }
      s = {};
      break;
    }
    // σ̇'s target: the share of the hardest braking, but not below the release −√(release_square)
    // (whose root is taken only where it may bind).
    const double pull = aggressiveness * std::clamp(rate.lo, -kMaxRateJerk, 0.0);
    const double target = square(pull) < release_square * (1 - kDecidedShare)
                              ? pull
                              : std::max(pull, -std::sqrt(release_square));
    s.jerk = std::clamp((target - s.acceleration) / step, jerk.lo, jerk.hi);
    if (!tick_keeps(q, s, limits, path->wafer(), margin)) return std::nullopt;
    ticks.push_back({s, step});
    s = advance(s, step);
    if (s.velocity < 0.0) return std::nullopt;  // the path would run backwards
  }
  if (ticks.empty()) ticks.push_back({{0.0, 1.0, 0.0, 0.0}, 0.0});
  return PathStop(path, at, aggressiveness, margin, std::move(ticks));
}

// The fastest stop at the hardest aggressiveness on the grid 1 − m·(1 − floor)/2^halvings, m = 0 …
// 2^halvings, that keeps its limits and margin, none when even the floor does not: where a harder
// stop fails, a softer one holds (the rule trades braking now for room later). Probed at 1 and at the
// next step down — where the hardest braking nearly holds, that ends it in two runs — then halved
// between the last that failed and the softest, which runs when nothing harder held or, `with_floor`,
// always (the stop that follows the plan can be faster than a harder one that barely holds).
template <class Run>
std::optional<PathStop> hardest_feasible(double floor, int halvings, bool with_floor, const Run& run) {
  const long long steps = 1LL << halvings;
  const auto lambda = [&](long long m) { return 1.0 - double(m) * (1.0 - floor) / double(steps); };
  for (long long m = 0; m < 2; ++m) {
    if (std::optional<PathStop> stop = run(lambda(m))) return stop;
  }
  std::optional<PathStop> held;
  long long failed = 1, ok = steps;
  while (ok - failed > 1) {
    const long long mid = (ok + failed) / 2;
    std::optional<PathStop> stop = run(lambda(mid));
    if (!stop) {
      failed = mid;
      continue;
    }
    ok = mid;
    if (!held || stop->duration() < held->duration()) held = std::move(stop);
  }
  if (!held || with_floor) {
    std::optional<PathStop> softest = run(lambda(steps));
    if (softest && (!held || softest->duration() < held->duration())) held = std::move(softest);
  }
  return held;
}

}  // namespace

void require_stop_request(const Path& path, double at, const StopLimits& limits) {
  if (!(at >= 0.0 && at <= path.duration())) {
    throw InputError("--at " + format_number(at) + " lies outside the motion [0, " +
                     format_number(path.duration()) + "] s");
  }
  for (const Axis a : kAllAxes) {
    if (!path.segments(a).empty() && !limits[a]) {
      throw InputError("limits: axis " + std::string(name_of(kAxes, a)) + " moves but has no drive limits");
    }
  }
}

PathStop::PathStop(std::shared_ptr<const Path> path, double at, double aggressiveness, double margin,
                   std::vector<Tick> ticks)
    : path_(std::move(path)),
      at_(at),
      aggressiveness_(aggressiveness),
      margin_(margin),
      ticks_(std::move(ticks)) {
  double t = 0.0;
  for (const Tick& tick : ticks_) {
    starts_.push_back(t);
    t += tick.duration;
  }
  duration_ = t;
  // Where the path's own end comes before σ reaches 0, the wafer rests there.
  const double left = path_->duration() - at_;
  for (std::size_t i = 0; i < ticks_.size(); ++i) {
    const State& r = ticks_[i].rate;
    if (advance(r, ticks_[i].duration).position >= left) {
      double lo = 0.0, hi = ticks_[i].duration;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (advance(r, mid).position < left ? lo : hi) = mid;
      }
      duration_ = starts_[i] + hi;
      break;
    }
  }
}

MoveState PathStop::at(double t) const {
  const bool resting = !(t < duration_);
  const std::size_t i = std::size_t(
      std::max<std::ptrdiff_t>(0, std::upper_bound(starts_.begin(), starts_.end(), t) - starts_.begin() - 1));
  const State s = resting ? State{} : advance(ticks_[i].rate, t - starts_[i]);
  const double tau =
      resting ? std::min(at_ + advance(ticks_[i].rate, duration_ - starts_[i]).position, path_->duration())
              : std::min(at_ + s.position, path_->duration());
  PerAxis<State> axes;
  for (const Axis a : kAllAxes) {
    const State q = path_->axis_at(a, tau);
    axes[a] = resting ? State{q.position, 0.0, 0.0, 0.0} : axis_state(q, s.velocity, s.acceleration, s.jerk);
  }
  return move_state_of(axes);
}

StopFigures stop_figures(const PathStop& stop, const StopLimits& limits) {
  StopFigures f;
  f.stop_time = stop.duration();
  f.min_slip_margin = kNoRateBound;
  std::vector<double> times;
  double t = 0.0;
  for (const PathStop::Tick& tick : stop.ticks()) {
    if (t < f.stop_time) times.push_back(t);
    t += tick.duration;
  }
  times.push_back(f.stop_time);
  const SlipCondition& w = stop.wafer();
  double last_speed = 0.0, last_t = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const MoveState s = stop.at(times[i]);
    const double a = s.wafer.magnitude();
    f.peak_wafer_acceleration = std::max(f.peak_wafer_acceleration, a);
    f.min_slip_margin = std::min(
        f.min_slip_margin, slip_margin(w.friction_coefficient, w.gravity, s.axes[Axis::kZ].acceleration, a));
    for (const Axis ax : kAllAxes) {
      if (limits[ax] && !within(s.axes[ax], *limits[ax])) f.limits_ok = false;
    }
    const State& r = s.axes[Axis::kR];
    const double speed = std::sqrt(square(r.velocity) + square(r.position * s.axes[Axis::kTheta].velocity) +
                                   square(s.axes[Axis::kZ].velocity));
    if (i > 0) f.path_length += 0.5 * (speed + last_speed) * (times[i] - last_t);
    last_speed = speed;
    last_t = times[i];
  }
  return f;
}

double required_margin(const Path& path, double at, double rate) {
  const SlipCondition& w = path.wafer();
  double least = kNoRateBound;
  // The least squared margin seen, (μ(g + z̈))²/|a|²: an instant clearly above it cannot hold the
  // least margin, so the exact margin (a root and a quotient) is taken only at the others.
  double least_square = kNoRateBound;
  ForwardJet jet(path);  // the instants ascend, as a stop reads them
  for (long long k = 0;; ++k) {
    const double tau = at + double(k) / rate;
    const PathJet q = jet.at(std::min(tau, path.duration()));
    const double margin_square = squared_margin(q, w);
    if (margin_square <= least_square * (1 + kDecidedShare)) {
      least = std::min(least, margin_at(q, w));
      least_square = std::min(least_square, margin_square);
    }
    if (tau >= path.duration()) return least;
  }
}

PathStop fastest_stop(const Path& path, double at, const StopLimits& limits, double rate) {
  require_stop_request(path, at, limits);
  const auto shared = std::make_shared<const Path>(path);
  const MoveState now = path.at(at);
  const bool resting = std::all_of(kAllAxes.begin(), kAllAxes.end(), [&](Axis a) {
    return now.axes[a].velocity == 0.0 && now.axes[a].acceleration == 0.0;
  });
  if (resting) {  // nothing to stop
    return PathStop(shared, at, 1.0, path.wafer().safety_factor, {{{0.0, 0.0, 0.0, 0.0}, 0.0}});
  }
  const double step = 1.0 / rate;
  const auto run = [&](double aggressiveness, double margin) {
    return simulate(shared, at, limits, step, aggressiveness, margin);
  };
  // The safety factor first, unless the plan is already below it at the request (the stop starts in
  // the plan's own state).
  const double safety_factor = path.wafer().safety_factor;
  const bool safe_now = margin_at(jet_at(path, at), path.wafer()) >= safety_factor;
  if (safe_now) {
    if (std::optional<PathStop> stop = hardest_feasible(
            kSafeFloor, kSafeHalvings, false, [&](double lambda) { return run(lambda, safety_factor); }))
      return *stop;
  }
  // Else the plan's own least margin on the rest of its path, which following the plan keeps.
  // To rounding: the plan's own states are found again at slightly different instants.
  const double margin = required_margin(path, at, rate) * (1 - kSlack);
  std::optional<PathStop> best = hardest_feasible(0.0, kAggressivenessHalvings, true,
                                                  [&](double lambda) { return run(lambda, margin); });
  if (!best) {
    throw InputError("limits: the motion breaks its own drive limits after " + format_number(at) +
                     " s, so no stop that follows it can keep them");
  }
  return *best;
}

}  // namespace takt
