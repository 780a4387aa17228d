#include "takt/ilc/learning_control.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/FFT>

#include "takt/error.hpp"
#include "takt/sim/simulation.hpp"

namespace takt {

void IlcSettings::validate() const {
  if (!std::isfinite(gain) || gain <= 0.0 || gain > 10.0) {
    throw InputError("--gain must be a finite number in (0, 10] (got " + format_number(gain) + ")");
  }
  if (!std::isfinite(cutoff) || cutoff <= 0.0) {
    throw InputError("--cutoff must be a finite number > 0 Hz (got " + format_number(cutoff) + ")");
  }
  if (iterations < 1 || iterations > 1000) {
    throw InputError("--iterations must be from 1 to 1000 (got " + std::to_string(iterations) + ")");
  }
}

double q_filter(double frequency, double cutoff) {
  return 1.0 / std::sqrt(1.0 + std::pow(frequency / cutoff, 8));
}

std::vector<double> ilc_update(std::span<const double> reference, std::span<const double> input,
                               std::span<const double> measured, double rate, const IlcSettings& settings) {
  settings.validate();
  if (!std::isfinite(rate) || rate <= 0.0) throw InputError("rate must be a finite number > 0 Hz");
  const std::size_t n = reference.size();
  if (input.size() != n || measured.size() != n || n < 2) {
    throw InputError("reference, input and measured must have the same samples (got " + std::to_string(n) +
                     ", " + std::to_string(input.size()) + ", " + std::to_string(measured.size()) + ")");
  }
  std::size_t m = 1;
  while (m < 2 * n) m <<= 1;
  std::vector<double> correction(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    correction[i] = (input[i] - reference[i]) + settings.gain * (reference[i] - measured[i]);
  }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, correction);
  for (std::size_t k = 0; k < m; ++k) {
    const double f = double(std::min(k, m - k)) * rate / double(m);
    spectrum[k] *= q_filter(f, settings.cutoff);
  }
  fft.inv(correction, spectrum);
  std::vector<double> next(n);
  for (std::size_t i = 0; i < n; ++i) next[i] = reference[i] + correction[i];
  return next;
}

double ilc_convergence_bound(const RobotModel& robot, const IlcSettings& settings) {
  // Encoder over command for the servo: ideal G = 1; P loop x/r = (Kp + kff·s)/(τm·s² + s + Kp).
  constexpr int kPoints = 4000;
  double bound = 0.0;
  for (int i = 1; i <= kPoints; ++i) {
    const double f = robot.rate / 2 * i / kPoints;
    std::complex<double> g = 1.0;
    if (robot.servo.kind == ServoModel::Kind::kProportional) {
      const std::complex<double> s(0.0, 2 * std::numbers::pi * f);
      const double kp = robot.servo.position_gain;
      g = (kp + robot.servo.velocity_feedforward * s) / (robot.servo.motor_time_constant * s * s + s + kp);
    }
    bound = std::max(bound, q_filter(f, settings.cutoff) * std::abs(1.0 - settings.gain * g));
  }
  return bound;
}

IlcRun run_ilc(const Profile& profile, const RobotModel& robot, const IlcSettings& settings) {
  settings.validate();
  robot.validate();
  const long long steps = simulation_steps(profile.duration(), robot);
  std::vector<double> reference(size_t(steps) + 1);
  Profile::Hint hint;
  for (long long k = 0; k <= steps; ++k)
    reference[size_t(k)] = profile.at(double(k) / robot.rate, hint).position;

  IlcRun run;
  run.convergence_bound = ilc_convergence_bound(robot, settings);
  std::vector<double> input = reference;
  for (int it = 0; it <= settings.iterations; ++it) {
    const SimulationResult r = simulate_command(input, profile.duration(), robot, true);
    std::vector<double> encoder(r.timeseries.size());
    IlcIteration cost;
    double sum = 0.0;
    for (std::size_t k = 0; k < encoder.size(); ++k) {
      encoder[k] = r.timeseries[k].encoder;
      const double e = reference[k] - encoder[k];
      sum += e * e;
      cost.max_error = std::max(cost.max_error, std::abs(e));
    }
    cost.rms_error = std::sqrt(sum / double(encoder.size()));
    cost.settling_time = r.settling_time;
    run.iterations.push_back(cost);
    const std::size_t count = run.iterations.size();
    if (count >= 3 && run.iterations[count - 1].rms_error > run.iterations[count - 2].rms_error &&
        run.iterations[count - 2].rms_error > run.iterations[count - 3].rms_error) {
      run.status = "diverging: the error grew over two iterations (convergence bound " +
                   format_number(run.convergence_bound) + "); lower --gain or --cutoff";
      run.input = input;
      return run;
    }
    if (it == settings.iterations) break;
    input = ilc_update(reference, input, encoder, robot.rate, settings);
  }
  run.input = input;
  run.converged = run.iterations.back().rms_error < run.iterations.front().rms_error;
  run.status =
      run.converged ? "converged" : "not converged: the error did not fall below the first iteration's";
  return run;
}

}  // namespace takt
