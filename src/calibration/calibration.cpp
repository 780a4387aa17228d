#include "takt/calibration/calibration.hpp"

#include <ceres/ceres.h>

#include <atomic>
#include <cmath>
#include <exception>
#include <random>
#include <set>
#include <thread>

#include "fit_statistics.hpp"
#include "residuals.hpp"
#include "run_fit.hpp"
#include "takt/error.hpp"
#include "takt/sim/spectrum.hpp"

namespace takt {
namespace {

using calibration::Channel;
using calibration::ChannelWeights;
using calibration::kChannelCount;

constexpr int kMaxIterations = 200;
constexpr double kFunctionTolerance = 1e-12;
constexpr double kParameterTolerance = 1e-10;
// After the multi-start, the noise weights are re-estimated and the fit repeated until no channel's
// noise changes by more than kReweightTolerance, at most kReweightPasses times.
constexpr int kReweightPasses = 4;
constexpr double kReweightTolerance = 0.01;
// A channel the model fits exactly keeps a noise of this share of its signal's rms (no 1/0 weight).
constexpr double kNoiseFloorShare = 1e-9;
constexpr double kNoiseFloor = 1e-15;
// The starts after the first: servo numbers and gains log-uniform within ×/÷ kStartSpread of the
// first start, dampings within ×/÷ kDampingSpread, frequencies within ±kFrequencySpread.
constexpr double kStartSpread = 2.0;
constexpr double kDampingSpread = 3.0;
constexpr double kFrequencySpread = 0.1;
// Inertia ratios from a stiff transmission's 0 start around an arm as heavy as its motor, ×/÷ 10.
constexpr double kTypicalInertiaRatio = 1.0;
constexpr double kInertiaRatioSpread = 10.0;
// The laser spectrum's peak is searched above this frequency (below it: the move itself) [Hz].
constexpr double kLowestModeFrequency = 1.0;
constexpr double kSpectrumResolution = 0.01;  // [Hz]

// What every start shares.
struct Setup {
  RobotModel robot;
  std::vector<RobotParameter> free;
  const CalibrationData* data = nullptr;
  std::vector<calibration::FreeDecay> decays;
  std::vector<std::optional<calibration::SettlingSamples>> samples;  ///< per run: settling-time runs'
};

// A settling-time run's command is sampled once, for robots down to this share of the starting
// robot's shortest period (a fit resamples where it goes below).
constexpr double kSamplePeriodShare = 0.5;

// One run's residual block: the weighted residuals of the run at the parameters.
class RunCost {
 public:
  RunCost(const Setup& s, std::size_t run, const ChannelWeights& w) : s_(s), run_(s.data->runs[run]), w_(w) {
    if (s.samples[run]) cached_ = &*s.samples[run];
  }
  bool operator()(double const* const* x, double* residuals) const {
    try {
      const RobotModel robot = calibration::robot_at(s_.robot, s_.free, {x[0], s_.free.size()});
      calibration::weigh(calibration::run_residuals(run_, robot, cached_), run_, w_, residuals);
      return true;
    } catch (const InputError&) {
      return false;  // e.g. a settling model with a repeated eigenvalue: the step is refused
    }
  }

 private:
  const Setup& s_;
  const CalibrationRun& run_;
  const ChannelWeights& w_;
  const calibration::SettlingSamples* cached_ = nullptr;
};

class ImpactCost {
 public:
  ImpactCost(const Setup& s, const calibration::FreeDecay& d, const ChannelWeights& w)
      : s_(s), d_(d), w_(w) {}
  bool operator()(double const* const* x, double* residuals) const {
    const RobotModel robot = calibration::robot_at(s_.robot, s_.free, {x[0], s_.free.size()});
    const std::vector<double> r = calibration::impact_residuals(d_, robot);
    for (std::size_t k = 0; k < r.size(); ++k) residuals[k] = r[k] * w_[std::size_t(Channel::kImpact)];
    return true;
  }

 private:
  const Setup& s_;
  const calibration::FreeDecay& d_;
  const ChannelWeights& w_;
};

template <class Cost, class... Args>
void add_block(ceres::Problem& problem, std::vector<double>& x, int residuals, Args&&... args) {
  auto* cost = new ceres::DynamicNumericDiffCostFunction<Cost, ceres::CENTRAL>(new Cost(args...));
  cost->AddParameterBlock(int(x.size()));
  cost->SetNumResiduals(residuals);
  problem.AddResidualBlock(cost, nullptr, x.data());
}

// The least-squares problem over x (which it refers to) with the weights w.
void build(ceres::Problem& problem, const Setup& s, std::vector<double>& x, const ChannelWeights& w) {
  for (std::size_t i = 0; i < s.data->runs.size(); ++i)
    add_block<RunCost>(problem, x, calibration::residual_count(s.data->runs[i]), s, i, w);
  for (const auto& d : s.decays) add_block<ImpactCost>(problem, x, int(d.z.size()), s, d, w);
  for (std::size_t i = 0; i < s.free.size(); ++i) {
    problem.SetParameterLowerBound(x.data(), int(i), s.free[i].lower(s.robot));
    problem.SetParameterUpperBound(x.data(), int(i), s.free[i].upper(s.robot));
  }
}

struct Fit {
  std::vector<double> x;
  double cost = INFINITY;
  int iterations = 0;
  bool converged = false;
};

Fit solve(const Setup& s, std::vector<double> x, const ChannelWeights& w) {
  ceres::Problem problem;
  build(problem, s, x, w);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = kMaxIterations;
  options.function_tolerance = kFunctionTolerance;
  options.parameter_tolerance = kParameterTolerance;
  options.num_threads = 1;  // the starts run in parallel instead
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  Fit fit;
  fit.x = x;
  fit.cost = summary.IsSolutionUsable() ? summary.final_cost : INFINITY;
  fit.iterations = int(summary.iterations.size());
  fit.converged = summary.termination_type == ceres::CONVERGENCE;
  return fit;
}

// The weighted residuals' Jacobian at x (dense, N × p) and their sum of squares.
std::pair<Eigen::MatrixXd, double> jacobian_at(const Setup& s, std::vector<double> x,
                                               const ChannelWeights& w) {
  ceres::Problem problem;
  build(problem, s, x, w);
  double cost = 0.0;
  ceres::CRSMatrix crs;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, &crs);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[std::size_t(r)]; k < crs.rows[std::size_t(r) + 1]; ++k) {
      j(r, crs.cols[std::size_t(k)]) = crs.values[std::size_t(k)];
    }
  }
  return {j, 2.0 * cost};
}

// Each channel's sum of squared residuals, residual count and measured signal's sum of squares at x.
struct ChannelTotals {
  std::array<double, kChannelCount> ssr{}, signal{};
  std::array<long long, kChannelCount> count{};
};

ChannelTotals totals_at(const Setup& s, const std::vector<double>& x) {
  const RobotModel robot = calibration::robot_at(s.robot, s.free, x);
  ChannelTotals t;
  const auto add = [&](Channel c, const std::vector<double>& r, const std::vector<double>& measured) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      t.ssr[std::size_t(c)] += r[k] * r[k];
      t.signal[std::size_t(c)] += measured[k] * measured[k];
    }
    t.count[std::size_t(c)] += (long long)r.size();
  };
  for (const CalibrationRun& run : s.data->runs) {
    const calibration::RunResiduals r = calibration::run_residuals(run, robot);
    add(Channel::kEncoder, r.encoder, run.encoder);
    add(Channel::kLaser, r.laser, run.laser);
    add(Channel::kAccelerometer, r.accelerometer, run.accelerometer);
  }
  for (const auto& d : s.decays) add(Channel::kImpact, calibration::impact_residuals(d, robot), d.z);
  return t;
}

// σ̂ per channel, √(SSR/(N − p·N/N_total)), floored; a channel without residuals weighs 1.
ChannelWeights weights_at(const Setup& s, const std::vector<double>& x, ChannelNoise* noise = nullptr) {
  const ChannelTotals t = totals_at(s, x);
  long long total = 0;
  for (const long long c : t.count) total += c;
  ChannelWeights w{};
  std::array<std::optional<double>, kChannelCount> sigma;
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    w[c] = 1.0;
    if (t.count[c] == 0) continue;
    const double dof = double(t.count[c]) * (1.0 - double(s.free.size()) / double(std::max(total, 1LL)));
    const double floor =
        std::max(kNoiseFloor, kNoiseFloorShare * std::sqrt(t.signal[c] / double(t.count[c])));
    sigma[c] = std::max(floor, std::sqrt(t.ssr[c] / std::max(dof, 1.0)));
    w[c] = 1.0 / *sigma[c];
  }
  if (noise) *noise = {sigma[0], sigma[1], sigma[2], sigma[3]};
  return w;
}

}  // namespace

namespace {

// The tip's spectral peak after the moves [Hz], from the laser, or the accelerometer where no run
// logged a laser: where the fit's frequency starts (none without either).
std::optional<double> vibration_peak(const CalibrationData& data, double rate) {
  std::vector<std::vector<double>> records;
  for (const auto channel : {&CalibrationRun::laser, &CalibrationRun::accelerometer}) {
    for (const CalibrationRun& run : data.runs) {
      const std::vector<double>& v = run.*channel;
      const auto first = std::size_t(std::ceil(run.end_of_move * rate));
      if (v.size() > first + 1) records.emplace_back(v.begin() + long(first), v.end());
    }
    if (!records.empty()) break;
  }
  if (records.empty()) return std::nullopt;
  const Spectrum s = energy_spectrum(records, rate, {.hann = true, .resolution = kSpectrumResolution});
  std::optional<std::size_t> peak;
  for (std::size_t k = 0; k < s.energy.size(); ++k) {
    if (s.frequency[k] < kLowestModeFrequency || s.frequency[k] >= 0.5 * rate) continue;
    if (!peak || s.energy[k] > s.energy[*peak]) peak = k;
  }
  if (!peak || !(s.energy[*peak] > 0.0)) return std::nullopt;
  return s.frequency[*peak];
}

// The first start: the robot file's values, the first mode's frequency and damping from the impact
// tests when there are any, else its frequency from the tip's spectral peak (laser or accelerometer).
std::vector<double> first_start(const Setup& s) {
  std::vector<double> x;
  for (const RobotParameter& p : s.free) x.push_back(p.get(s.robot));
  std::optional<ModalEstimate> impact;
  if (!s.data->impacts.empty()) {
    std::vector<ImpactRecord> records;
    for (const ImpactTest& i : s.data->impacts) records.push_back(i.record);
    impact = identify_mode(records);
  }
  const std::optional<double> peak = impact ? std::nullopt : vibration_peak(*s.data, s.robot.rate);
  for (std::size_t i = 0; i < s.free.size(); ++i) {
    const RobotParameter& p = s.free[i];
    if (!p.is_mode_field() || p.mode() != 0) continue;
    if (p.field() == RobotParameter::Field::kModeFrequency && (impact || peak)) {
      x[i] = impact ? impact->frequency : *peak;
    }
    if (p.field() == RobotParameter::Field::kModeDamping && impact) x[i] = impact->damping;
  }
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = std::clamp(x[i], s.free[i].lower(s.robot), s.free[i].upper(s.robot));
  return x;
}

// A uniform number in [0, 1) from the engine's bits (the same on every platform).
double uniform(std::mt19937_64& engine) {
  return double(engine() >> 11) * 0x1.0p-53;
}

// The other starts, drawn around the first.
std::vector<std::vector<double>> starts(const Setup& s, const CalibrationOptions& o) {
  std::vector<std::vector<double>> out{first_start(s)};
  std::mt19937_64 engine(o.seed);
  using Field = RobotParameter::Field;
  for (int k = 1; k < o.starts; ++k) {
    std::vector<double> x = out.front();
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double u = 2.0 * uniform(engine) - 1.0;  // in [−1, 1)
      switch (s.free[i].field()) {
        case Field::kModeFrequency:
          x[i] *= 1.0 + kFrequencySpread * u;
          break;
        case Field::kVelocityFeedforward:
          x[i] = 0.5 * (u + 1.0);
          break;
        case Field::kModeDamping:
          x[i] = std::max(x[i], 1e-3) * std::pow(kDampingSpread, u);
          break;
        case Field::kModeInertiaRatio:
          x[i] = std::max(x[i], kTypicalInertiaRatio) * std::pow(kInertiaRatioSpread, u);
          break;
        default:
          x[i] *= std::pow(kStartSpread, u);
          break;
      }
      x[i] = std::clamp(x[i], s.free[i].lower(s.robot), s.free[i].upper(s.robot));
    }
    out.push_back(std::move(x));
  }
  return out;
}

// Every start fitted under the same weights, `threads` at a time.
std::vector<Fit> fit_starts(const Setup& s, const std::vector<std::vector<double>>& x0,
                            const ChannelWeights& w, int threads) {
  std::vector<Fit> fits(x0.size());
  std::vector<std::exception_ptr> errors(x0.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < x0.size(); i = next++) {
      try {
        fits[i] = solve(s, x0[i], w);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads, int(x0.size())); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return fits;
}

// Each parameter's magnitude, what a relative change of it is: its value, or where that is 0 (a
// feed-forward share, a damping) the width of its range up to 1.
Eigen::VectorXd parameter_magnitude(const Setup& s, const std::vector<double>& x) {
  Eigen::VectorXd scale(Eigen::Index(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double range = s.free[i].upper(s.robot) - s.free[i].lower(s.robot);
    scale(Eigen::Index(i)) = x[i] != 0.0 ? std::abs(x[i]) : std::min(1.0, range);
  }
  return scale;
}

void check_inputs(const std::vector<RobotParameter>& free, const CalibrationData& data,
                  const CalibrationOptions& o) {
  if (free.empty()) throw InputError("free: names no parameter to fit");
  std::set<std::pair<int, std::size_t>> seen;
  for (const RobotParameter& p : free) {
    if (!seen.emplace(int(p.field()), p.is_mode_field() ? p.mode() : 0).second) {
      throw InputError("free: '" + p.name() + "' is listed twice");
    }
  }
  if (data.runs.empty() && data.impacts.empty()) throw InputError("run: no [[run]] or [[impact]] to fit to");
  if (o.starts < 1) throw InputError("fit.starts must be at least 1");
}

}  // namespace

CalibrationResult calibrate(const RobotModel& robot, const std::vector<RobotParameter>& free,
                            const CalibrationData& data, const CalibrationOptions& options) {
  robot.validate();
  check_inputs(free, data, options);
  Setup s{robot, free, &data, {}};
  for (const ImpactTest& i : data.impacts) s.decays.push_back(calibration::free_decay(i.record));
  for (const CalibrationRun& run : data.runs) {
    s.samples.emplace_back();
    if (!run.has_log())
      s.samples.back() = calibration::settling_samples(*run.profile, robot, kSamplePeriodShare);
  }

  const std::vector<std::vector<double>> x0 = starts(s, options);
  const ChannelWeights first_weights = weights_at(s, x0.front());
  const std::vector<Fit> fits = fit_starts(s, x0, first_weights, options.threads);
  CalibrationResult out;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    out.start_costs.push_back(fits[i].cost);
    if (fits[i].cost < fits[std::size_t(out.chosen_start)].cost) out.chosen_start = int(i);
  }
  Fit best = fits[std::size_t(out.chosen_start)];
  if (!std::isfinite(best.cost))
    throw InputError("the fit failed from every start (the model cannot be evaluated)");
  out.iterations = best.iterations;
  // Re-weigh each channel by the noise its residuals show, and refit, until the weights settle.
  ChannelWeights w = weights_at(s, best.x);
  for (int pass = 0; pass < kReweightPasses; ++pass) {
    best = solve(s, best.x, w);
    out.iterations += best.iterations;
    const ChannelWeights next = weights_at(s, best.x, &out.noise);
    double change = 0.0;
    for (std::size_t c = 0; c < kChannelCount; ++c) change = std::max(change, std::abs(next[c] / w[c] - 1.0));
    w = next;
    if (change <= kReweightTolerance) break;
  }
  out.cost = best.cost;
  out.converged = best.converged;
  out.robot = calibration::robot_at(robot, free, best.x);
  if (out.noise.laser) out.robot.sensor_noise = *out.noise.laser;

  const auto [jacobian, ssr] = jacobian_at(s, best.x, w);
  const calibration::FitStatistics stats =
      calibration::fit_statistics(jacobian, ssr, parameter_magnitude(s, best.x));
  out.residuals = int(jacobian.rows());
  out.reciprocal_condition = stats.reciprocal_condition;
  for (std::size_t i = 0; i < free.size(); ++i) {
    FittedParameter p{free[i].name(), x0[std::size_t(out.chosen_start)][i], free[i].get(out.robot)};
    p.identifiable = stats.identifiable[i];
    p.std_error = stats.std_error[i];
    if (p.std_error)
      p.ci95 = {{p.value - stats.t_quantile * *p.std_error, p.value + stats.t_quantile * *p.std_error}};
    if (!p.identifiable) out.unidentifiable_parameters.push_back(p.name);
    out.parameters.push_back(std::move(p));
  }
  out.identifiable = out.unidentifiable_parameters.empty();
  for (const CalibrationRun& run : data.runs) out.runs.push_back(calibration::run_fit(run, out.robot));
  return out;
}

}  // namespace takt
