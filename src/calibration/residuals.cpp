#include "residuals.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "takt/sim/simulation.hpp"

namespace takt::calibration {
namespace {

// A settling-time run whose model leaves no residual at all: its envelope is taken as this share
// of the band, so the log stays finite and the residual large.
constexpr double kEnvelopeFloorShare = 1e-6;
// An undamped model's envelope does not decay: the residual is then taken at this rate [1/s].
constexpr double kSlowestDecayRate = 1e-3;
// Valid robot-file values a numerical derivative's probe is pulled back into.
constexpr double kDampingCeiling = 0.999999;

double valid(const RobotParameter& p, double v) {
  using Field = RobotParameter::Field;
  switch (p.field()) {
    case Field::kVelocityFeedforward:
      return std::clamp(v, 0.0, 1.0);
    case Field::kModeDamping:
      return std::clamp(v, 0.0, kDampingCeiling);
    case Field::kModeInertiaRatio:
      return std::clamp(v, 0.0, kMaxInertiaRatio);
    default:
      return v;
  }
}

std::vector<double> difference(const std::vector<double>& model, const std::vector<double>& measured) {
  std::vector<double> r(measured.size());
  for (std::size_t k = 0; k < r.size(); ++k) r[k] = model[k] - measured[k];
  return r;
}

double settling_residual(const CalibrationRun& run, const RobotModel& robot, const SettlingSamples* cached) {
  const SettlingModel model(robot);
  const SettlingPrediction p = cached && cached->period <= model.shortest_period()
                                   ? model.predict(cached->samples)
                                   : model.predict(*run.profile);
  const double band = robot.settling.band;
  const double t = *run.settling_time;
  const double envelope = std::max(p.envelope(t), kEnvelopeFloorShare * band);
  const double rate = std::max(p.envelope_decay_rate(t), kSlowestDecayRate);
  // To first order, how much later than measured the model's envelope reaches the band [s].
  return std::log(envelope / band) / rate;
}

}  // namespace

RobotModel robot_at(const RobotModel& base, const std::vector<RobotParameter>& free,
                    std::span<const double> x) {
  RobotModel robot = base;
  for (std::size_t i = 0; i < free.size(); ++i) free[i].set(robot, valid(free[i], x[i]));
  return robot;
}

SettlingSamples settling_samples(const Profile& profile, const RobotModel& robot, double share) {
  const double period = share * SettlingModel(robot).shortest_period();
  return {period, command_samples(profile, period)};
}

RunResiduals run_residuals(const CalibrationRun& run, const RobotModel& robot,
                           const SettlingSamples* cached) {
  RunResiduals r;
  if (!run.has_log()) {
    r.settling.push_back(settling_residual(run, robot, cached));
    return r;
  }
  const ResponseTrace trace = trace_response(run.command, robot);
  if (!run.encoder.empty()) r.encoder = difference(trace.encoder, run.encoder);
  if (!run.laser.empty()) r.laser = difference(trace.tip, run.laser);
  if (!run.accelerometer.empty()) {
    r.accelerometer = difference(tip_acceleration(trace.tip, robot.rate), run.accelerometer);
  }
  return r;
}

FreeDecay free_decay(const ImpactRecord& record) {
  std::size_t peak = 0;
  double mean = 0.0;
  for (const double z : record.z) mean += z;
  mean /= double(record.z.size());
  for (std::size_t k = 1; k < record.z.size(); ++k) {
    if (std::abs(record.z[k] - mean) > std::abs(record.z[peak] - mean)) peak = k;
  }
  FreeDecay d;
  for (std::size_t k = peak; k < record.z.size(); ++k) {
    d.tau.push_back(record.t[k] - record.t[peak]);
    d.z.push_back(record.z[k]);
  }
  return d;
}

std::vector<double> impact_residuals(const FreeDecay& decay, const RobotModel& robot) {
  const ArmMode& mode = robot.modes.front();
  const double w = 2.0 * std::numbers::pi * mode.frequency;
  const double sigma = mode.damping * w;
  const double wd = w * std::sqrt(std::max(0.0, 1.0 - mode.damping * mode.damping));
  const auto n = Eigen::Index(decay.tau.size());
  Eigen::MatrixXd basis(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double tau = decay.tau[std::size_t(k)];
    const double e = std::exp(-sigma * tau);
    basis(k, 0) = e * std::cos(wd * tau);
    basis(k, 1) = e * std::sin(wd * tau);
    basis(k, 2) = 1.0;
  }
  const Eigen::Map<const Eigen::VectorXd> z(decay.z.data(), n);
  const Eigen::VectorXd c = basis.colPivHouseholderQr().solve(z);
  const Eigen::VectorXd r = basis * c - z;
  return {r.data(), r.data() + r.size()};
}

int residual_count(const CalibrationRun& run) {
  if (!run.has_log()) return 1;
  const auto channels = int(!run.encoder.empty()) + int(!run.laser.empty()) + int(!run.accelerometer.empty());
  return channels * int(run.command.size());
}

void weigh(const RunResiduals& r, const CalibrationRun& run, const ChannelWeights& w, double* out) {
  const auto copy = [&](const std::vector<double>& v, Channel c) {
    for (const double e : v) *out++ = e * w[std::size_t(c)];
  };
  copy(r.encoder, Channel::kEncoder);
  copy(r.laser, Channel::kLaser);
  copy(r.accelerometer, Channel::kAccelerometer);
  for (const double e : r.settling) *out++ = e / run.settling_time_std;
}

}  // namespace takt::calibration
