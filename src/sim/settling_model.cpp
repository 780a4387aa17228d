#include "takt/sim/settling_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "takt/error.hpp"
#include "takt/math/bisection.hpp"
#include "takt/profile/breakpoints.hpp"
#include "takt/sim/servo_plant.hpp"

namespace takt {
namespace {

using Complex = std::complex<double>;

// 8-point Gauss–Legendre on [−1, 1]: exact for polynomials of degree 15.
constexpr std::array<double, 8> kNodes = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                          -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                          0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kWeights = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                            0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                            0.2223810344533745, 0.1012285362903763};
// Oscillation over one sub-interval ≤ π/2: the rule's error on e^{iωτ} is below 1e-10.
constexpr double kPiecesPerPeriod = 4.0;
// The backward scan for the last exceedance steps by this share of the shortest period.
constexpr double kScanPerPeriod = 40.0;
constexpr double kNeverSettles = 1e6;  // [s]: an undamped residual's envelope
// Bisections of the settling times: the envelope's band crossing to 0.1 µs, the tip's to 1 ns.
constexpr int kEnvelopeHalvings = 60;
constexpr double kEnvelopeSettlingResolution = 1e-7;  // [s]
constexpr int kCrossingHalvings = 50;
constexpr double kSettlingTimeResolution = 1e-9;  // [s]

}  // namespace

CommandSamples command_samples(const Profile& profile, double shortest_period) {
  CommandSamples s;
  s.travel_time = profile.duration();
  s.distance = profile.distance();
  const std::vector<double> b = breakpoints(profile);
  const double longest = shortest_period / kPiecesPerPeriod;
  const auto sub_intervals = [&](std::size_t p) {
    return std::max<std::size_t>(1, std::size_t(std::ceil((b[p + 1] - b[p]) / longest)));
  };
  std::size_t nodes = 0;
  for (std::size_t p = 0; p + 1 < b.size(); ++p) nodes += kNodes.size() * sub_intervals(p);
  s.time.reserve(nodes);
  s.weight.reserve(nodes);
  s.state.reserve(nodes);
  for (std::size_t p = 0; p + 1 < b.size(); ++p) {
    const double length = b[p + 1] - b[p];
    const std::size_t count = sub_intervals(p);
    const double h = length / double(count);
    s.piece_first.push_back(s.time.size());
    s.piece_start.push_back(b[p]);
    s.piece_h.push_back(h);
    for (std::size_t j = 0; j < count; ++j) {
      const double centre = b[p] + (double(j) + 0.5) * h;
      for (std::size_t i = 0; i < kNodes.size(); ++i) {
        const double t = centre + 0.5 * h * kNodes[i];
        s.time.push_back(t);
        s.weight.push_back(0.5 * h * kWeights[i]);
        s.state.push_back(profile.at(t));
      }
    }
  }
  s.piece_first.push_back(s.time.size());
  return s;
}

namespace {

// The ideal servo: states (z, z′) per mode, driven by the command's acceleration, the one input.
void ideal_modes(const RobotModel& robot, Eigen::MatrixXd& a, Eigen::MatrixXd& b, Eigen::RowVectorXd& c) {
  const int n = 2 * int(robot.modes.size());
  a = Eigen::MatrixXd::Zero(n, n);
  b = Eigen::MatrixXd::Zero(n, 1);
  c = Eigen::RowVectorXd::Zero(n);
  for (std::size_t i = 0; i < robot.modes.size(); ++i) {
    const ArmMode& m = robot.modes[i];
    const double w = 2.0 * std::numbers::pi * m.frequency;
    const int r = 2 * int(i);
    a(r, r + 1) = 1.0;
    a(r + 1, r) = -w * w;
    a(r + 1, r + 1) = -2.0 * m.damping * w;
    b(r + 1, 0) = -w * w * m.gain;
    c(r) = 1.0;
  }
}

// The P servo's plant with its loop closed, v_c = Kp·(x_c − x) + kff·v: inputs (x_c, v).
void servo_loop(const RobotModel& robot, Eigen::MatrixXd& a, Eigen::MatrixXd& b, Eigen::RowVectorXd& c) {
  const ServoPlant plant = servo_plant(robot);
  const double kp = robot.servo.position_gain;
  a = plant.a;
  a.col(0) -= kp * plant.b;
  b = Eigen::MatrixXd(plant.a.rows(), 2);
  b.col(0) = kp * plant.b;
  b.col(1) = robot.servo.velocity_feedforward * plant.b;
  c = plant.tip;
}

}  // namespace

SettlingModel::SettlingModel(const RobotModel& robot) : robot_(robot) {
  robot_.validate();
  ideal_ = robot_.servo.kind == ServoModel::Kind::kIdeal;
  inputs_ = ideal_ ? 1 : 2;
  Eigen::MatrixXd a, b;
  Eigen::RowVectorXd c;
  if (ideal_) {
    ideal_modes(robot_, a, b, c);
  } else {
    servo_loop(robot_, a, b, c);
  }
  const auto n = int(a.rows());
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(a);
  if (eigen.info() != Eigen::Success) throw InputError("settling model: no eigendecomposition of the robot");
  const Eigen::MatrixXcd v = eigen.eigenvectors();
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(v);
  const auto& sigma = svd.singularValues();
  if (!(sigma(sigma.size() - 1) > 1e-10 * sigma(0))) {
    throw InputError(
        "settling model: the robot's servo and modes have a repeated eigenvalue (e.g. a critically "
        "damped servo, 4·Kp·τm = 1); change position_gain or motor_time_constant slightly");
  }
  const Eigen::MatrixXcd v_inv = v.inverse();
  const Eigen::MatrixXcd vb = v_inv * b.cast<Complex>();
  const Eigen::RowVectorXcd cv = c.cast<Complex>() * v;
  shortest_period_ = INFINITY;
  for (int k = 0; k < n; ++k) {
    lambda_.push_back(eigen.eigenvalues()(k));
    tip_.push_back(cv(k));
    for (int j = 0; j < inputs_; ++j) input_.push_back(vb(k, j));
    steady_.push_back(ideal_ ? Complex(0.0) : v_inv(k, 0));
    const double im = std::abs(lambda_.back().imag());
    if (im > 0.0) shortest_period_ = std::min(shortest_period_, 2.0 * std::numbers::pi / im);
  }
  // Fast real poles need short pieces too (a time constant as a quarter "period").
  for (const Complex& l : lambda_)
    shortest_period_ = std::min(shortest_period_, 2.0 * std::numbers::pi / std::abs(l));
}

double SettlingPrediction::envelope(double sigma) const {
  double e = 0.0;
  for (const auto& [amplitude, rate] : envelope_terms) e += amplitude * std::exp(rate * sigma);
  return e;
}

double SettlingPrediction::envelope_decay_rate(double sigma) const {
  double e = 0.0, slope = 0.0;
  for (const auto& [amplitude, rate] : envelope_terms) {
    const double term = amplitude * std::exp(rate * sigma);
    e += term;
    slope += rate * term;
  }
  return e > 0.0 ? -slope / e : 0.0;
}

SettlingPrediction SettlingModel::predict(const Profile& profile) const {
  return predict(command_samples(profile, shortest_period_));
}

SettlingPrediction SettlingModel::predict(const CommandSamples& s) const {
  const std::size_t n = lambda_.size();
  const double T = s.travel_time;
  // Modal state at T: q_k = Σ w·e^{λ(T−τ)}·(V⁻¹B u(τ))_k. Per sub-interval, e^{λ(T−τ)} is its
  // centre's exponential (stepped from one sub-interval to the next) times a node offset shared by the
  // piece, so each sub-interval sums its weighted inputs against the offsets in real-times-complex
  // products and meets its centre once; the input weights V⁻¹B multiply the whole sum at the end.
  std::vector<Complex> q(n, Complex(0.0));
  for (std::size_t k = 0; k < n; ++k) {
    const Complex l = lambda_[k];
    Complex first_input(0.0), second_input(0.0);  // Σ against position and velocity, or acceleration
    for (std::size_t p = 0; p + 1 < s.piece_first.size(); ++p) {
      const double h = s.piece_h[p];
      std::array<Complex, 8> offset;
      for (std::size_t i = 0; i < 8; ++i) offset[i] = std::exp(-l * (0.5 * h * kNodes[i]));
      const Complex step = std::exp(-l * h);
      Complex centre = std::exp(l * (T - (s.piece_start[p] + 0.5 * h)));
      for (std::size_t first = s.piece_first[p]; first < s.piece_first[p + 1]; first += 8) {
        Complex first_sum(0.0), second_sum(0.0);
        for (std::size_t i = 0; i < 8; ++i) {
          const State& u = s.state[first + i];
          const double w = s.weight[first + i];
          if (ideal_) {
            first_sum += offset[i] * (w * u.acceleration);
          } else {
            first_sum += offset[i] * (w * u.position);
            second_sum += offset[i] * (w * u.velocity);
          }
        }
        first_input += centre * first_sum;
        if (!ideal_) second_input += centre * second_sum;
        centre *= step;
      }
    }
    const Complex drive =
        ideal_ ? input_[k] * first_input : input_[k * 2] * first_input + input_[k * 2 + 1] * second_input;
    q[k] = drive - steady_[k] * s.distance;  // relative to the rest state at the distance
  }
  // The free response after T: z(σ) = Re Σ c_k e^{λ_k σ}, c_k = (CV)_k q_k; its envelope Σ |c_k| e^{Re λ σ}.
  std::vector<Complex> c(n);
  for (std::size_t k = 0; k < n; ++k) c[k] = tip_[k] * q[k];
  const auto tip = [&](double t) {
    Complex z(0.0);
    for (std::size_t k = 0; k < n; ++k) z += c[k] * std::exp(lambda_[k] * t);
    return z.real();
  };
  SettlingPrediction out;
  out.travel_time = T;
  for (std::size_t k = 0; k < n; ++k) out.envelope_terms.emplace_back(std::abs(c[k]), lambda_[k].real());
  for (std::size_t k = 0; k < n; ++k) out.free_response.emplace_back(c[k], lambda_[k]);
  const auto envelope = [&](double t) { return out.envelope(t); };
  const double band = robot_.settling.band;
  out.residual_amplitude = envelope(0.0);
  if (out.residual_amplitude > band) {
    double slowest = 0.0;
    for (const Complex& l : lambda_) slowest = std::max(slowest, 1.0 / std::max(-l.real(), 1e-300));
    double hi = std::min(slowest, kNeverSettles);
    while (envelope(hi) > band && hi < kNeverSettles) hi = std::min(2.0 * hi, kNeverSettles);
    const auto above_band = [&](double t) { return envelope(t) > band; };
    out.envelope_settling = bisect({0.0, hi}, above_band, kEnvelopeHalvings, kEnvelopeSettlingResolution).hi;
  }
  // The last exceedance at or before min(envelope crossing, window), scanned backwards; none: settled at 0.
  const double window = robot_.settling.window;
  const double start = std::min(out.envelope_settling, window);
  if (std::abs(tip(window)) > band) return out;  // not settled within the window
  const double step = shortest_period_ / kScanPerPeriod;
  double later = start;
  for (double t = start; t > 0.0;) {
    const double earlier = std::max(0.0, t - step);
    if (std::abs(tip(earlier)) > band) {
      // |z(earlier)| > band ≥ |z| on (…, later]: bisect the crossing.
      const auto outside_band = [&](double t) { return std::abs(tip(t)) > band; };
      out.settling_time =
          bisect({earlier, later}, outside_band, kCrossingHalvings, kSettlingTimeResolution).hi;
      return out;
    }
    later = t = earlier;
  }
  out.settling_time = 0.0;
  return out;
}

}  // namespace takt
