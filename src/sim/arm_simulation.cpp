#include "takt/sim/arm_simulation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "takt/coordinated/motor_extremes.hpp"
#include "takt/math/bisection.hpp"
#include "takt/physics/slip.hpp"
#include "takt/physics/wafer_acceleration.hpp"

namespace takt {
namespace {

// The tabulated model's grid of extensions [mm]: the frequency moves by far less than its own
// uncertainty over one millimetre.
constexpr double kTableSpacing = 1.0;

// A mode's state (d, d′) and its inputs (p, q, e) within a step: d″ = −ω²d − 2ζωd′ − ω²·gain·u,
// u = p + q·τ + e·exp(−τ/τm).
constexpr int kModeStates = 2;
constexpr int kModeInputs = 3;

std::size_t index_of(Direction d) {
  return std::size_t(d);
}

}  // namespace

ArmDynamics::ArmDynamics(const ArmModel& arm, double rate, FrequencyModel model, double r_lo, double r_hi,
                         const Kinematics& kinematics)
    : arm_(arm), kinematics_(kinematics), rate_(rate), r_lo_(r_lo) {
  arm_.validate();
  const double dt = 1.0 / rate;
  const double tau = arm_.servo.motor_time_constant;
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();  // (x, v, v_c): x′ = v, v′ = (v_c − v)/τm
  m(0, 1) = 1.0;
  m(1, 1) = -1.0 / tau;
  m(1, 2) = 1.0 / tau;
  const Eigen::Matrix3d e = (m * dt).exp();
  servo_ = {e(0, 0), e(0, 1), e(1, 0), e(1, 1), e(0, 2), e(1, 2)};
  const auto points = std::size_t(std::max(0.0, std::ceil((r_hi - r_lo) / kTableSpacing))) + 1;
  for (std::size_t i = 0; i < arm_.modes.size(); ++i) {
    const FrequencyCurve& f = arm_.modes[i].frequency;
    std::vector<ModeStep> steps;
    if (f.constant()) {
      steps.push_back(discretize(i, f.at(0.0)));
    } else if (model == FrequencyModel::kTabulated) {
      for (std::size_t k = 0; k < points; ++k)
        steps.push_back(discretize(i, f.at(r_lo + double(k) * kTableSpacing)));
    }
    table_.push_back(std::move(steps));
  }
  spacing_ = kTableSpacing;
}

ArmDynamics::ModeStep ArmDynamics::discretize(std::size_t mode, double frequency) const {
  const ArmModeSpec& s = arm_.modes[mode];
  const double w = 2.0 * std::numbers::pi * frequency;
  constexpr int n = kModeStates + kModeInputs;
  Eigen::Matrix<double, n, n> m = Eigen::Matrix<double, n, n>::Zero();
  m(0, 1) = 1.0;
  m(1, 0) = -w * w;
  m(1, 1) = -2.0 * s.damping * w;
  m(1, 2) = m(1, 4) = -w * w * s.gain;
  m(2, 3) = 1.0;
  m(4, 4) = -1.0 / arm_.servo.motor_time_constant;
  const Eigen::Matrix<double, n, n> e = (m / rate_).exp();
  ModeStep out;
  out.frequency = frequency;
  out.phi = {e(0, 0), e(0, 1), e(1, 0), e(1, 1)};
  for (int r = 0; r < kModeStates; ++r) {
    for (int c = 0; c < kModeInputs; ++c) out.gamma[std::size_t(r * kModeInputs + c)] = e(r, kModeStates + c);
  }
  return out;
}

const ArmDynamics::ModeStep* ArmDynamics::tabulated(std::size_t mode, double r) const {
  const std::vector<ModeStep>& steps = table_[mode];
  if (steps.empty()) return nullptr;
  if (steps.size() == 1) return &steps.front();
  const double k = std::round((r - r_lo_) / spacing_);
  return &steps[std::size_t(std::clamp(k, 0.0, double(steps.size() - 1)))];
}

namespace {

// One axis' actual motion over a step: at its start, and the within-step values at its end.
struct AxisStep {
  double x0 = 0.0, v0 = 0.0, a0 = 0.0, j = 0.0;  // start; j: the command's jerk (ideal servo)
  double x1 = 0.0, v1 = 0.0, a1 = 0.0;           // end, before the next command
  double decay = 0.0;  // a(τ) = a0·exp(−τ/τm) for the P servo; 0 when it follows the command exactly
};

// The servo state of one axis, advanced one tick towards the command.
class AxisServo {
 public:
  AxisServo(const ArmDynamics& arm, double start) : arm_(&arm), x_(start) {}
  AxisStep step(const State& now, const State& next) {
    const ServoModel& s = arm_->arm().servo;
    if (s.kind == ServoModel::Kind::kIdeal)
      return {now.position,  now.velocity,  now.acceleration,  now.jerk,
              next.position, next.velocity, next.acceleration, 0.0};
    const double v_c = s.position_gain * (now.position - x_) + s.velocity_feedforward * now.velocity;
    const auto& p = arm_->servo_step();
    AxisStep out;
    out.x0 = x_;
    out.v0 = v_;
    out.a0 = (v_c - v_) / s.motor_time_constant;
    x_ = p[0] * out.x0 + p[1] * out.v0 + p[4] * v_c;
    v_ = p[2] * out.x0 + p[3] * out.v0 + p[5] * v_c;
    out.x1 = x_;
    out.v1 = v_;
    out.a1 = (v_c - v_) / s.motor_time_constant;
    out.decay = 1.0;
    return out;
  }

 private:
  const ArmDynamics* arm_;
  double x_ = 0.0;
  double v_ = 0.0;
};

// The servos of an arm: one per axis, or on a frog-leg or SCARA arm one per motor and z's, the
// motors' steps mapped to the hand's r and θ through the linkage.
class ArmServos {
 public:
  ArmServos(const ArmDynamics& arm, const PolarPoint& start)
      : arm_(&arm),
        axes_{{AxisServo(arm, start[Axis::kR]), AxisServo(arm, start[Axis::kTheta]),
               AxisServo(arm, start[Axis::kZ])}} {
    if (arm.kinematics().polar()) return;
    const std::array<double, 2> q = arm.kinematics().inverse({start[Axis::kR], start[Axis::kTheta]});
    axes_[Axis::kR] = AxisServo(arm, q[0]);
    axes_[Axis::kTheta] = AxisServo(arm, q[1]);
  }

  // The actual motion over the tick from `now` towards `next` (the commands at the tick's ends).
  PerAxis<AxisStep> step(const MoveState& now, const MoveState& next) {
    PerAxis<AxisStep> s;
    s[Axis::kZ] = axes_[Axis::kZ].step(now.axes[Axis::kZ], next.axes[Axis::kZ]);
    if (arm_->kinematics().polar()) {
      for (const Axis a : {Axis::kR, Axis::kTheta}) s[a] = axes_[a].step(now.axes[a], next.axes[a]);
      return s;
    }
    // A run steps from each tick's command to the next: the last step's `next` is this one's `now`.
    const JointJets q_now = primed_ ? q_next_ : arm_->kinematics().motor_jets(polar_jets(now));
    const JointJets q_next = arm_->kinematics().motor_jets(polar_jets(next));
    q_next_ = q_next;
    primed_ = true;
    const AxisStep m1 = axes_[Axis::kR].step(state_of(q_now.first), state_of(q_next.first));
    const AxisStep m2 = axes_[Axis::kTheta].step(state_of(q_now.second), state_of(q_next.second));
    const JointJets start =
        arm_->kinematics().hand_jets({{m1.x0, m1.v0, m1.a0, 0.0}, {m2.x0, m2.v0, m2.a0, 0.0}});
    const JointJets end =
        arm_->kinematics().hand_jets({{m1.x1, m1.v1, m1.a1, 0.0}, {m2.x1, m2.v1, m2.a1, 0.0}});
    s[Axis::kR] = held(start.first, end.first);
    s[Axis::kTheta] = held(start.second, end.second);
    return s;
  }

 private:
  static State state_of(const Jet& j) { return {j[0], j[1], j[2], j[3]}; }
  // A hand axis over a step from its jets at the step's ends, its acceleration held first-order.
  [[nodiscard]] AxisStep held(const Jet& a, const Jet& b) const {
    return {a[0], a[1], a[2], (b[2] - a[2]) * arm_->rate(), b[0], b[1], b[2], 0.0};
  }

  const ArmDynamics* arm_;
  PerAxis<AxisServo> axes_;
  JointJets q_next_{};
  bool primed_ = false;
};

// The wafer acceleration a mode sees over a step, as its inputs (p, q, e): the servo's own
// acceleration exactly (an exponential, or the command's a + j·τ), the product terms (centripetal,
// Coriolis, r's change under θ̈) by first-order hold between the step's ends.
std::array<double, kModeInputs> mode_inputs(Direction driven_by, const PerAxis<AxisStep>& s, double rate) {
  const AxisStep& r = s[Axis::kR];
  const AxisStep& th = s[Axis::kTheta];
  double gain = 1.0;  // the linear part: gain × the driving axis' acceleration
  const AxisStep* axis = &s[Axis::kZ];
  double n0 = 0.0, n1 = 0.0;  // the rest at the step's start and end
  if (driven_by == Direction::kRadial) {
    axis = &r;
    n0 = -r.x0 * th.v0 * th.v0;
    n1 = -r.x1 * th.v1 * th.v1;
  } else if (driven_by == Direction::kTangential) {
    axis = &th;
    gain = r.x0;
    n0 = 2.0 * r.v0 * th.v0;
    n1 = 2.0 * r.v1 * th.v1 + (r.x1 - r.x0) * th.a1;
  }
  const double slope = (n1 - n0) * rate;
  if (axis->decay > 0.0) return {n0, slope, gain * axis->a0};
  return {gain * axis->a0 + n0, gain * axis->j + slope, 0.0};
}

struct ModeState {
  double d = 0.0, dd = 0.0;
  ArmDynamics::ModeStep exact;  // the last per-step discretization, reused while f is unchanged
};

// One tick of the modes; returns the deflection per direction at the tick's start.
std::array<double, kDirectionCount> advance_modes(const ArmDynamics& arm, std::vector<ModeState>& modes,
                                                  const PerAxis<AxisStep>& s) {
  std::array<double, kDirectionCount> deflection{};
  const double r = s[Axis::kR].x0;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const ArmModeSpec& spec = arm.arm().modes[i];
    ModeState& m = modes[i];
    deflection[index_of(spec.direction)] += m.d;
    const ArmDynamics::ModeStep* step = arm.tabulated(i, r);
    if (step == nullptr) {
      const double f = spec.frequency.at(r);
      if (f != m.exact.frequency) m.exact = arm.discretize(i, f);
      step = &m.exact;
    }
    const std::array<double, kModeInputs> u = mode_inputs(spec.driven_by, s, arm.rate());
    const auto& g = step->gamma;
    const double d = step->phi[0] * m.d + step->phi[1] * m.dd + g[0] * u[0] + g[1] * u[1] + g[2] * u[2];
    m.dd = step->phi[2] * m.d + step->phi[3] * m.dd + g[3] * u[0] + g[4] * u[1] + g[5] * u[2];
    m.d = d;
  }
  return deflection;
}

double magnitude(const std::array<double, kDirectionCount>& d) {
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

// Noise-free settling: from settle_from until the last tick outside the band (as the one-axis
// simulation counts it, so that the two agree on the same move).
std::optional<double> settling_of(const std::vector<double>& size, long long first, double settle_from,
                                  double band, double dt) {
  const auto last = static_cast<long long>(size.size()) - 1;
  long long outside = -1;
  for (long long k = last; k >= first; --k) {
    if (size[std::size_t(k)] > band) {
      outside = k;
      break;
    }
  }
  if (outside == last) return std::nullopt;
  return outside < 0 ? 0.0 : std::max(0.0, double(outside + 1) * dt - settle_from);
}

// The ticks 0 … last of a run: its figures, |deflection| per tick, the modes' states after it.
struct Ticks {
  ArmRun run;
  std::vector<double> size;
  std::vector<ModeState> modes;
  double radius = 0.0;  // r of the last tick
};

Ticks run_ticks(const Path& path, const ArmDynamics& arm, double settle_from, long long last,
                bool keep_timeseries) {
  const double dt = 1.0 / arm.rate();
  const auto first = static_cast<long long>(std::ceil(settle_from * arm.rate()));
  ArmServos servos(arm, path.start());
  Ticks out{{},
            std::vector<double>(std::size_t(last) + 1, 0.0),
            std::vector<ModeState>(arm.arm().modes.size()),
            path.start()[Axis::kR]};
  ArmRun& run = out.run;
  run.settle_from = settle_from;
  const SlipCondition& wafer = path.wafer();
  MoveState now = path.at(0.0);
  for (long long k = 0; k <= last; ++k) {
    const MoveState next = path.at(double(k + 1) * dt);
    const PerAxis<AxisStep> s = servos.step(now, next);
    const std::array<double, kDirectionCount> deflection = advance_modes(arm, out.modes, s);
    const double d = magnitude(deflection);
    out.size[std::size_t(k)] = d;
    out.radius = s[Axis::kR].x1;
    const WaferAcceleration w = wafer_acceleration(
        {s[Axis::kR].x0, s[Axis::kR].v0, s[Axis::kR].a0, s[Axis::kTheta].v0, s[Axis::kTheta].a0});
    run.peak_wafer_acceleration = std::max(run.peak_wafer_acceleration, w.magnitude());
    run.min_slip_margin = std::min(run.min_slip_margin, slip_margin(wafer.friction_coefficient, wafer.gravity,
                                                                    s[Axis::kZ].a0, w.magnitude()));
    for (const Axis a : kAllAxes)
      run.max_tracking_error[a] =
          std::max(run.max_tracking_error[a], std::abs(now.axes[a].position - s[a].x0));
    if (k >= first) {
      for (const Direction dir : kAllDirections)
        run.residual_peak[index_of(dir)] =
            std::max(run.residual_peak[index_of(dir)], std::abs(deflection[index_of(dir)]));
      run.residual_magnitude = std::max(run.residual_magnitude, d);
    }
    if (keep_timeseries) {
      ArmSample sample{double(k) * dt, {}, {}, deflection, d};
      for (const Axis a : kAllAxes) {
        sample.command[a] = now.axes[a].position;
        sample.actual[a] = s[a].x0;
      }
      run.timeseries.push_back(sample);
    }
    now = next;
  }
  return out;
}

// The free decay's envelope from the modes' states at extension r: per direction the sum of each
// mode's amplitude √(d² + ((d′ + σd)/ω_d)²) decaying as exp(−σt), σ = ζω; the magnitude bound is the
// directions' root sum of squares.
double envelope(const ArmDynamics& arm, const std::vector<ModeState>& modes, double r, double t) {
  std::array<double, kDirectionCount> per{};
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const ArmModeSpec& spec = arm.arm().modes[i];
    const double w = 2.0 * std::numbers::pi * spec.frequency.at(r);
    const double sigma = spec.damping * w;
    const double wd = w * std::sqrt(1.0 - spec.damping * spec.damping);
    const double b = (modes[i].dd + sigma * modes[i].d) / wd;
    per[index_of(spec.direction)] += std::hypot(modes[i].d, b) * std::exp(-sigma * t);
  }
  return magnitude(per);
}

// The envelope's bound is this tight in time [s]: far below a servo tick.
constexpr double kEnvelopeWidth = 1e-6;
constexpr int kArmEnvelopeHalvings = 80;

}  // namespace

// Whether the arm leaves the band after the window although its last tick there is inside: the last
// tick may fall where a ringing mode crosses zero. Only when the free decay's envelope is still above
// the band there is the run extended (until the envelope is inside, at most one window more) and its
// ticks past the window looked at.
bool leaves_the_band_later(const Path& path, const ArmDynamics& arm, double settle_from, long long steps,
                           const Ticks& ticks) {
  const double band = arm.arm().settling.band;
  const auto above = [&](double t) { return envelope(arm, ticks.modes, ticks.radius, t) > band; };
  if (!above(0.0)) return false;
  const double window = arm.arm().settling.window;
  const double decay =
      above(window) ? window : bisect(Bracket{0.0, window}, above, kArmEnvelopeHalvings, kEnvelopeWidth).hi;
  const auto longer = steps + static_cast<long long>(std::ceil(decay * arm.rate()));
  const Ticks extended = run_ticks(path, arm, settle_from, longer, false);
  return std::any_of(extended.size.begin() + steps, extended.size.end(), [&](double d) { return d > band; });
}

ArmRun simulate_arm(const Path& path, const ArmDynamics& arm, double settle_from, bool keep_timeseries) {
  const auto steps =
      static_cast<long long>(std::ceil((settle_from + arm.arm().settling.window) * arm.rate()));
  const auto first = static_cast<long long>(std::ceil(settle_from * arm.rate()));
  Ticks ticks = run_ticks(path, arm, settle_from, steps, keep_timeseries);
  ticks.run.settling_time =
      settling_of(ticks.size, first, settle_from, arm.arm().settling.band, 1.0 / arm.rate());
  if (ticks.run.settling_time && leaves_the_band_later(path, arm, settle_from, steps, ticks))
    ticks.run.settling_time.reset();
  return std::move(ticks.run);
}

ArmRun settling_bound(const Path& path, const ArmDynamics& arm, double settle_from, double tail) {
  const double window = arm.arm().settling.window;
  const double band = arm.arm().settling.band;
  const double simulated = std::min(tail, window);
  const auto steps = static_cast<long long>(std::ceil((settle_from + simulated) * arm.rate()));
  const auto first = static_cast<long long>(std::ceil(settle_from * arm.rate()));
  Ticks ticks = run_ticks(path, arm, settle_from, steps, false);
  const double dt = 1.0 / arm.rate();
  // Within the simulated stretch: the last tick outside the band (its end counts as outside).
  std::optional<double> sampled = settling_of(ticks.size, first, settle_from, band, dt);
  const double stop = double(steps) * dt - settle_from;
  const auto above = [&](double t) { return envelope(arm, ticks.modes, ticks.radius, t) > band; };
  double decay = 0.0;
  if (above(0.0)) {
    if (above(window - stop)) return std::move(ticks.run);  // unsettled within the window
    decay = bisect(Bracket{0.0, window - stop}, above, kArmEnvelopeHalvings, kEnvelopeWidth).hi;
  }
  ticks.run.settling_time = decay > 0.0 ? stop + decay : sampled.value_or(stop);
  ticks.run.residual_magnitude =
      std::max(ticks.run.residual_magnitude, envelope(arm, ticks.modes, ticks.radius, 0.0));
  return std::move(ticks.run);
}

}  // namespace takt
