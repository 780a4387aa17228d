#include "takt/sim/simulation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "takt/error.hpp"
#include "takt/physics/slip.hpp"

namespace takt {
namespace {

// The continuous-time mode block: states (z, z′) per mode, input the axis acceleration a.
void add_modes(Eigen::MatrixXd& m, int first, int input, const std::vector<ArmMode>& modes) {
  for (size_t i = 0; i < modes.size(); ++i) {
    const double w = 2.0 * std::numbers::pi * modes[i].frequency;
    const int r = first + 2 * int(i);
    m(r, r + 1) = 1.0;
    m(r + 1, r) = -w * w;
    m(r + 1, r + 1) = -2.0 * modes[i].damping * w;
    m(r + 1, input) = -w * w * modes[i].gain;
  }
}

struct Slip {
  double accel_limit = INFINITY;  // the wafer slides past these (Eq 12–13 without a safety factor)
  double decel_limit = INFINITY;
  double velocity = 0.0;  // relative to the end effector
  double displacement = 0.0;
  bool sliding = false;

  // One step of Coulomb stick-slip with the axis acceleration a; returns the wafer's acceleration.
  double step(double a, double dt) {
    if (!sliding) {
      if (a <= accel_limit && -a <= decel_limit) return a;
      sliding = true;
    }
    // Friction drives the wafer towards the end effector's motion, at its limit.
    const double direction = velocity != 0.0 ? -std::copysign(1.0, velocity) : std::copysign(1.0, a);
    const double wafer = direction > 0.0 ? accel_limit : -decel_limit;
    const double before = velocity;
    velocity += (wafer - a) * dt;
    if (before != 0.0 && (velocity > 0.0) != (before > 0.0)) {
      // The relative motion stops within the step: stick again if the end effector allows.
      velocity = 0.0;
      sliding = !(a <= accel_limit && -a <= decel_limit);
    }
    displacement += velocity * dt;
    return sliding ? wafer : a;
  }
};

}  // namespace

ModeChain::ModeChain(const std::vector<ArmMode>& modes, double dt) : n_(2 * int(modes.size())) {
  // Augmented with (a, j): a′ = j, j′ = 0, so that the exponential integrates a + j·τ exactly.
  const int size = n_ + 2;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(size, size);
  add_modes(m, 0, n_, modes);
  m(n_, n_ + 1) = 1.0;
  const Eigen::MatrixXd e = (m * dt).exp();
  phi_.resize(size_t(n_ * n_));
  gamma_.resize(size_t(n_ * 2));
  for (int r = 0; r < n_; ++r) {
    for (int c = 0; c < n_; ++c) phi_[size_t(r * n_ + c)] = e(r, c);
    gamma_[size_t(2 * r)] = e(r, n_);
    gamma_[size_t(2 * r + 1)] = e(r, n_ + 1);
  }
  state_.assign(size_t(n_), 0.0);
  next_.assign(size_t(n_), 0.0);
}

double ModeChain::step(double a, double j) {
  for (int r = 0; r < n_; ++r) {
    double s = gamma_[size_t(2 * r)] * a + gamma_[size_t(2 * r + 1)] * j;
    for (int c = 0; c < n_; ++c) s += phi_[size_t(r * n_ + c)] * state_[size_t(c)];
    next_[size_t(r)] = s;
  }
  std::swap(state_, next_);
  return tip();
}

double ModeChain::tip() const {
  double z = 0.0;
  for (int r = 0; r < n_; r += 2) z += state_[size_t(r)];
  return z;
}

void ModeChain::reset() {
  std::fill(state_.begin(), state_.end(), 0.0);
}

SimulationResult simulate(const Profile& profile, const RobotModel& robot, bool keep_timeseries) {
  robot.validate();
  const double dt = 1.0 / robot.rate;
  const double duration = profile.duration();
  const auto steps = static_cast<long long>(std::ceil((duration + robot.settling.window) * robot.rate));
  const auto end_of_move = static_cast<long long>(std::ceil(duration * robot.rate));

  Slip slip;
  if (robot.wafer) {
    TiltSlipModel m;
    m.friction_coefficient = robot.wafer->friction_coefficient;
    m.tilt_accel_deg = robot.wafer->tilt_accel_deg;
    m.tilt_decel_deg = robot.wafer->tilt_decel_deg;
    m.wafer_mass = robot.wafer->mass;
    m.drag = robot.wafer->drag;
    const SlipLimits limits = tilt_slip_limits(m);
    slip.accel_limit = limits.acceleration;
    slip.decel_limit = limits.deceleration;
  }

  // Servo: states (x, v) of the axis and the modes; the velocity command v_c is held over a step.
  const bool ideal = robot.servo.kind == ServoModel::Kind::kIdeal;
  const int n_modes = 2 * int(robot.modes.size());
  ModeChain modes(robot.modes, dt);
  Eigen::MatrixXd servo_phi;
  Eigen::VectorXd servo_gamma, servo_state;
  if (!ideal) {
    const int n = 2 + n_modes;
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n + 1, n + 1);
    const double tau = robot.servo.motor_time_constant;
    m(0, 1) = 1.0;
    m(1, 1) = -1.0 / tau;
    m(1, n) = 1.0 / tau;
    add_modes(m, 2, n, robot.modes);
    // The modes see a = v′ = (v_c − v)/τm: fold that into their rows.
    for (int r = 3; r < n; r += 2) {
      const double coupling = m(r, n);
      m(r, n) = coupling / tau;
      m(r, 1) = -coupling / tau;
    }
    const Eigen::MatrixXd e = (m * dt).exp();
    servo_phi = e.topLeftCorner(n, n);
    servo_gamma = e.topRightCorner(n, 1);
    servo_state = Eigen::VectorXd::Zero(n);
  }

  SimulationResult result;
  result.travel_time = duration;
  result.repeats = robot.settling.repeats;
  std::vector<double> tip(size_t(steps) + 1, 0.0);
  Profile::Hint hint;
  for (long long k = 0; k <= steps; ++k) {
    const double t = double(k) * dt;
    const State command = profile.at(t, hint);
    double encoder, accel;
    if (ideal) {
      encoder = command.position;
      accel = command.acceleration;
      if (k < steps) tip[size_t(k) + 1] = modes.step(command.acceleration, command.jerk);
    } else {
      encoder = servo_state[0];
      const double v_c = robot.servo.position_gain * (command.position - encoder) +
                         robot.servo.velocity_feedforward * command.velocity;
      accel = (v_c - servo_state[1]) / robot.servo.motor_time_constant;
      servo_state = servo_phi * servo_state + servo_gamma * v_c;
      double z = 0.0;
      for (int r = 2; r < 2 + n_modes; r += 2) z += servo_state[r];
      if (k < steps) tip[size_t(k) + 1] = z;
    }
    const double wafer_accel = slip.step(accel, dt);
    result.peak_wafer_acceleration = std::max(result.peak_wafer_acceleration, std::abs(wafer_accel));
    result.max_tracking_error = std::max(result.max_tracking_error, std::abs(command.position - encoder));
    if (k >= end_of_move) result.residual_peak = std::max(result.residual_peak, std::abs(tip[size_t(k)]));
    if (keep_timeseries) {
      result.timeseries.push_back(
          {t, command.position, encoder, command.position - encoder, tip[size_t(k)], slip.displacement});
    }
  }
  result.wafer_slip = std::abs(slip.displacement);

  // Settling over noisy repeats of the laser reading.
  double total = 0.0;
  bool all_settled = true;
  for (int r = 0; r < robot.settling.repeats; ++r) {
    std::mt19937_64 rng(robot.settling.seed + std::uint64_t(r));
    std::normal_distribution<double> noise(0.0, robot.sensor_noise);
    long long last_outside = -1;
    for (long long k = end_of_move; k <= steps; ++k) {
      const double z = tip[size_t(k)] + (robot.sensor_noise > 0.0 ? noise(rng) : 0.0);
      if (std::abs(z) > robot.settling.band) last_outside = k;
    }
    std::optional<double> settling;
    if (last_outside < steps) {
      settling = last_outside < 0 ? 0.0 : std::max(0.0, double(last_outside + 1) * dt - duration);
      total += *settling;
    } else {
      all_settled = false;
    }
    result.repeat_settling_times.push_back(settling);
  }
  if (all_settled && robot.settling.repeats > 0) result.settling_time = total / robot.settling.repeats;
  return result;
}

}  // namespace takt
