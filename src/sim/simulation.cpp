#include "takt/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "takt/error.hpp"
#include "takt/physics/slip.hpp"
#include "takt/sim/servo_plant.hpp"

namespace takt {
namespace {

// The continuous-time mode block of M (row-major, `size` wide): states (z, z′) per mode from row
// `first`, driven by the axis acceleration in column `input`.
void add_modes(std::vector<double>& m, int size, int first, int input, const std::vector<ArmMode>& modes) {
  for (size_t i = 0; i < modes.size(); ++i) {
    const double w = 2.0 * std::numbers::pi * modes[i].frequency;
    const int r = first + 2 * int(i);
    m[size_t(r * size + r + 1)] = 1.0;
    m[size_t((r + 1) * size + r)] = -w * w;
    m[size_t((r + 1) * size + r + 1)] = -2.0 * modes[i].damping * w;
    m[size_t((r + 1) * size + input)] = -w * w * modes[i].gain;
  }
}

// SplitMix64: a counter-based generator, the same numbers on every platform.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace

// Box–Muller on two hashed uniforms.
double laser_noise(unsigned seed, int repeat, long long k) {
  const std::uint64_t key = mix(mix(std::uint64_t(seed)) ^ (std::uint64_t(repeat) << 40) ^ std::uint64_t(k));
  const double u1 = (double(key >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = double(mix(key) >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

namespace {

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

ModeChain::ModeChain(const std::vector<ArmMode>& modes, double dt) {
  // Inputs (a, j) with a′ = j: the exponential integrates a + j·τ over the step exactly.
  const int n = 2 * int(modes.size());
  const int size = n + 2;
  std::vector<double> m(size_t(size * size), 0.0);
  add_modes(m, size, 0, n, modes);
  m[size_t(n * size + n + 1)] = 1.0;
  system_ = DiscreteLti(m, n, 2, dt);
}

double ModeChain::step(double a, double j) {
  const double inputs[2] = {a, j};
  system_.step(inputs);
  return tip();
}

double ModeChain::tip() const {
  double z = 0.0;
  const auto s = system_.state();
  for (size_t r = 0; r < s.size(); r += 2) z += s[r];
  return z;
}

long long simulation_steps(double duration, const RobotModel& robot) {
  return static_cast<long long>(std::ceil((duration + robot.settling.window) * robot.rate));
}

namespace {

// The wafer's stick-slip at the robot wafer's real thresholds (no safety factor); none: never slips.
Slip wafer_slip(const RobotModel& robot) {
  Slip slip;
  if (robot.wafer) {
    const SlipLimits limits = tilt_slip_limits(*robot.wafer);
    slip.accel_limit = limits.acceleration;
    slip.decel_limit = limits.deceleration;
  }
  return slip;
}

// The P servo's linear system (servo_plant), the velocity command v_c held over a step.
DiscreteLti servo_system(const ServoPlant& plant, double dt) {
  const auto n = int(plant.a.rows());
  const int size = n + 1;
  std::vector<double> m(size_t(size * size), 0.0);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) m[size_t(r * size + c)] = plant.a(r, c);
    m[size_t(r * size + n)] = plant.b(r);
  }
  return DiscreteLti(m, n, 1, dt);
}

// One servo tick: what the encoder reads, the axis' acceleration, and the tip one tick later.
struct Tick {
  double encoder = 0.0;
  double acceleration = 0.0;
  double next_tip = 0.0;
};

// The robot's linear part, servo and arm modes, ticked by the command. Ideal servo: the modes are
// driven by the command's acceleration; P servo: one system of the axis and the modes, the velocity
// command v_c held over a step.
class ServoAxis {
 public:
  explicit ServoAxis(const RobotModel& robot)
      : robot_(robot),
        ideal_(robot.servo.kind == ServoModel::Kind::kIdeal),
        modes_(robot.modes, 1.0 / robot.rate) {
    if (ideal_) return;
    plant_ = servo_plant(robot);
    servo_ = servo_system(plant_, 1.0 / robot.rate);
  }

  Tick tick(const State& command) {
    if (ideal_)
      return Tick{command.position, command.acceleration, modes_.step(command.acceleration, command.jerk)};
    const auto before = servo_.state();
    const double encoder = before[0];
    const double v_c = robot_.servo.position_gain * (command.position - encoder) +
                       robot_.servo.velocity_feedforward * command.velocity;
    const double accel = dot(plant_.acceleration, before) + plant_.acceleration_input * v_c;
    const auto after = servo_.step(std::span(&v_c, 1));
    return Tick{encoder, accel, dot(plant_.tip, after)};
  }
  [[nodiscard]] bool ideal() const { return ideal_; }

 private:
  static double dot(const Eigen::RowVectorXd& row, std::span<const double> state) {
    double sum = 0.0;
    for (std::size_t i = 0; i < state.size(); ++i) sum += row(Eigen::Index(i)) * state[i];
    return sum;
  }

  const RobotModel& robot_;
  bool ideal_;
  ModeChain modes_;
  ServoPlant plant_;
  DiscreteLti servo_;
};

// Settling over noisy repeats of the laser reading. The noise of sample k in repeat r is a pure
// function of (seed, r, k), so the window is scanned from its end back to the last sample outside
// the band and no earlier sample is drawn.
void settle_repeats(const std::vector<double>& tip, long long end_of_move, double duration,
                    const RobotModel& robot, SimulationResult& result) {
  const long long steps = static_cast<long long>(tip.size()) - 1;
  const double dt = 1.0 / robot.rate;
  double total = 0.0;
  bool all_settled = true;
  for (int r = 0; r < robot.settling.repeats; ++r) {
    long long last_outside = -1;
    for (long long k = steps; k >= end_of_move; --k) {
      const double z = tip[size_t(k)] + robot.sensor_noise * laser_noise(robot.settling.seed, r, k);
      if (std::abs(z) > robot.settling.band) {
        last_outside = k;
        break;
      }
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
}

// The simulation proper, for any command: `command(k)` is the commanded state at t = k/rate.
template <class Command>
SimulationResult run(Command&& command_at, double duration, const RobotModel& robot, bool keep_timeseries) {
  robot.validate();
  const double dt = 1.0 / robot.rate;
  const long long steps = simulation_steps(duration, robot);
  const auto end_of_move = static_cast<long long>(std::ceil(duration * robot.rate));
  Slip slip = wafer_slip(robot);
  ServoAxis axis(robot);
  const bool ideal = axis.ideal();
  SimulationResult result;
  result.travel_time = duration;
  result.repeats = robot.settling.repeats;
  std::vector<double> tip(size_t(steps) + 1, 0.0);
  for (long long k = 0; k <= steps; ++k) {
    const double t = double(k) * dt;
    const State command = command_at(k);
    // The last tick's system step is not taken: nothing reads the tip after the window.
    const Tick now =
        k < steps || !ideal ? axis.tick(command) : Tick{command.position, command.acceleration, 0.0};
    if (k < steps) tip[size_t(k) + 1] = now.next_tip;
    const double encoder = now.encoder;
    const double wafer_accel = slip.step(now.acceleration, dt);
    result.peak_wafer_acceleration = std::max(result.peak_wafer_acceleration, std::abs(wafer_accel));
    result.max_tracking_error = std::max(result.max_tracking_error, std::abs(command.position - encoder));
    if (k >= end_of_move) result.residual_peak = std::max(result.residual_peak, std::abs(tip[size_t(k)]));
    if (keep_timeseries) {
      result.timeseries.push_back(
          {t, command.position, encoder, command.position - encoder, tip[size_t(k)], slip.displacement});
    }
  }
  result.wafer_slip = std::abs(slip.displacement);
  settle_repeats(tip, end_of_move, duration, robot, result);
  return result;
}

}  // namespace

// Velocity, acceleration and jerk of a sampled command by differences, the ends held (the P servo
// uses only the position and, with feed-forward, the velocity).
State differenced_state(std::span<const double> command, long long k, double rate) {
  const auto last = static_cast<long long>(command.size()) - 1;
  auto at = [&](long long i) { return command[size_t(std::clamp<long long>(i, 0, last))]; };
  const double v = (at(k + 1) - at(k - 1)) * 0.5 * rate;
  const double a = (at(k + 1) - 2 * at(k) + at(k - 1)) * rate * rate;
  const double j = (at(k + 2) - 3 * at(k + 1) + 3 * at(k) - at(k - 1)) * rate * rate * rate;
  return State{at(k), v, a, j};
}

ResponseTrace trace_response(std::span<const State> command, const RobotModel& robot) {
  robot.validate();
  ServoAxis axis(robot);
  ResponseTrace trace;
  trace.encoder.resize(command.size());
  trace.tip.assign(command.size(), 0.0);
  for (std::size_t k = 0; k < command.size(); ++k) {
    const Tick now = axis.tick(command[k]);
    trace.encoder[k] = now.encoder;
    if (k + 1 < command.size()) trace.tip[k + 1] = now.next_tip;
  }
  return trace;
}

std::vector<double> tip_acceleration(std::span<const double> tip, double rate) {
  std::vector<double> a(tip.size(), 0.0);
  for (std::size_t k = 1; k + 1 < tip.size(); ++k)
    a[k] = (tip[k + 1] - 2.0 * tip[k] + tip[k - 1]) * rate * rate;
  if (a.size() >= 3) {
    a.front() = a[1];
    a.back() = a[a.size() - 2];
  }
  return a;
}

SimulationResult simulate(const Profile& profile, const RobotModel& robot, bool keep_timeseries) {
  Profile::Hint hint;
  const double dt = 1.0 / robot.rate;
  return run([&](long long k) { return profile.at(double(k) * dt, hint); }, profile.duration(), robot,
             keep_timeseries);
}

SimulationResult simulate_command(std::span<const double> command, double duration, const RobotModel& robot,
                                  bool keep_timeseries) {
  robot.validate();
  const long long steps = simulation_steps(duration, robot);
  if (command.size() != size_t(steps) + 1) {
    throw InputError("the command has " + std::to_string(command.size()) +
                     " samples; the move and its window need " + std::to_string(steps + 1) + " at " +
                     format_number(robot.rate) + " Hz");
  }
  return run([&](long long k) { return differenced_state(command, k, robot.rate); }, duration, robot,
             keep_timeseries);
}

}  // namespace takt
