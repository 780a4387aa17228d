#include "takt/sim/noisy_settling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "takt/math/bisection.hpp"

namespace takt {
namespace {

// A reading further inside the band than this many σ leaves it with probability below 1e-9: over a
// window's readings, a share of the mean settling below 1e-5 of the window.
constexpr double kQuietSigmas = 6.0;
// The chance that every later reading stays inside, below which earlier readings cannot matter.
constexpr double kNegligibleChance = 1e-15;
// Bisection of the time at which the residual's envelope falls kQuietSigmas inside the band, to a
// reading.
constexpr int kQuietHalvings = 40;

// Readings go back in blocks of this many: a block that cannot reach `quiet` is stepped over at once.
constexpr long long kBlock = 16;

// The noise-free tip at readings k = last, last − 1, …, each mode's term stepped back by e^{−λ·dt}
// (a term grows backwards as it decays forwards, so its relative rounding stays that of one step per
// reading). A complex pair's two terms are conjugate: one of them, doubled, stands for both.
class BackwardReadings {
 public:
  BackwardReadings(const SettlingPrediction& p, double rate, long long last) {
    const double dt = 1.0 / rate;
    for (const auto& [c, lambda] : p.free_response) {
      if (lambda.imag() < 0.0) continue;
      const double weight = lambda.imag() > 0.0 ? 2.0 : 1.0;
      Term t;
      t.value = weight * c * std::exp(lambda * (double(last) * dt - p.travel_time));
      t.magnitude = std::abs(t.value);
      t.back = std::exp(-lambda * dt);
      t.block_back = std::exp(-lambda * (double(kBlock) * dt));
      t.growth = std::abs(t.back);
      t.block_growth = std::abs(t.block_back);
      // |d/dσ| of the term over a block behind the current reading, per unit of its magnitude [1/s].
      t.slope = std::abs(lambda) * std::max(1.0, t.block_growth);
      terms_.push_back(t);
    }
    dt_ = dt;
  }
  // The tip at the current reading.
  [[nodiscard]] double tip() const {
    double sum = 0.0;
    for (const Term& t : terms_) sum += t.value.real();
    return sum;
  }
  // A bound on |tip| over the current reading and the kBlock − 1 before it.
  [[nodiscard]] double block_bound() const {
    double slope = 0.0;
    for (const Term& t : terms_) slope += t.magnitude * t.slope;
    return std::abs(tip()) + slope * double(kBlock) * dt_;
  }
  void step_back() {
    for (Term& t : terms_) {
      t.value = times(t.value, t.back);
      t.magnitude *= t.growth;
    }
  }
  void step_back_block() {
    for (Term& t : terms_) {
      t.value = times(t.value, t.block_back);
      t.magnitude *= t.block_growth;
    }
  }

 private:
  struct Term {
    std::complex<double> value, back, block_back;
    double magnitude = 0.0, growth = 1.0, block_growth = 1.0, slope = 0.0;
  };
  // Real arithmetic: std::complex's product checks for infinities on every call.
  static std::complex<double> times(std::complex<double> a, std::complex<double> b) {
    return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
  }
  std::vector<Term> terms_;
  double dt_ = 0.0;
};

// P(|z + n| > band) for n ~ N(0, σ²). With a quiet level inside the band, a reading beyond it
// lies at least 2·band − kQuietSigmas·σ > kQuietSigmas·σ from the far side: only the near side counts.
double chance_outside(double z, double band, double sigma, bool far_side) {
  const double scale = 1.0 / (sigma * std::numbers::sqrt2);
  const double near = 0.5 * std::erfc((band - std::abs(z)) * scale);
  return far_side ? near + 0.5 * std::erfc((band + std::abs(z)) * scale) : near;
}

}  // namespace

std::optional<double> mean_noisy_settling(const SettlingPrediction& prediction, const RobotModel& robot) {
  if (!prediction.settling_time) return std::nullopt;
  const double sigma = robot.sensor_noise, band = robot.settling.band;
  if (!(sigma > 0.0)) return prediction.settling_time;
  // Readings within `quiet` of zero cannot leave the band (none are, when the noise is that wide).
  const bool wide = !(band > kQuietSigmas * sigma);
  const double quiet = wide ? 0.0 : band - kQuietSigmas * sigma;
  const double window = robot.settling.window;
  if (!wide && prediction.envelope(0.0) <= quiet) return 0.0;
  // Readings from the end of the move to the window's end, as simulate() takes them; none after
  // the envelope falls to `quiet` can leave the band.
  const double T = prediction.travel_time, rate = robot.rate;
  const auto first = static_cast<long long>(std::ceil(T * rate));
  long long last = static_cast<long long>(std::ceil((T + window) * rate));
  if (!wide && prediction.envelope(window) < quiet) {
    const auto loud = [&](double s) { return prediction.envelope(s) > quiet; };
    const double calm = bisect({0.0, window}, loud, kQuietHalvings, 1.0 / rate).hi;
    last = std::min(last, static_cast<long long>(std::ceil((T + calm) * rate)));
  }
  // Backwards: reading k is the last outside with the chance it is outside times the chance that
  // every later one is inside; settling then starts at the next reading.
  BackwardReadings readings(prediction, rate, last);
  double mean = 0.0, inside_after = 1.0;
  for (long long k = last; k >= first && inside_after > kNegligibleChance;) {
    if (!wide && k - kBlock >= first && readings.block_bound() <= quiet) {
      readings.step_back_block();
      k -= kBlock;
      continue;
    }
    // A block that may reach `quiet`: reading by reading.
    for (const long long before = std::max(first, k - kBlock + 1) - 1; k > before; --k) {
      const double tip = readings.tip();
      if (std::abs(tip) > quiet) {
        const double outside = chance_outside(tip, band, sigma, wide);
        mean += inside_after * outside * std::max(0.0, double(k + 1) / rate - T);
        inside_after *= 1.0 - outside;
      }
      readings.step_back();
    }
  }
  return mean;
}

double mean_noisy_move_and_settle(const SettlingPrediction& prediction, const RobotModel& robot) {
  return prediction.travel_time +
         mean_noisy_settling(prediction, robot).value_or(prediction.envelope_settling);
}

}  // namespace takt
