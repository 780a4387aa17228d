#include "takt/sim/modal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "takt/error.hpp"
#include "takt/sim/spectrum.hpp"

namespace takt {
namespace {

constexpr std::size_t kMinSamples = 16;
constexpr double kUniformTolerance = 1e-6;  // relative spread of the sample interval
constexpr double kResolution = 0.01;        // [Hz] before interpolation
constexpr double kPeakShare = 0.05;         // peaks below this share of the largest are noise

ModalEstimate identify_one(const ImpactRecord& r, std::size_t index) {
  const std::string at = "impact " + std::to_string(index + 1);
  if (r.t.size() != r.z.size() || r.t.size() < kMinSamples) {
    throw InputError(at + ": needs at least 16 samples of t and z");
  }
  const double dt = (r.t.back() - r.t.front()) / double(r.t.size() - 1);
  if (!(dt > 0.0)) throw InputError(at + ": t must increase");
  for (std::size_t i = 1; i < r.t.size(); ++i) {
    if (std::abs(r.t[i] - r.t[i - 1] - dt) >
        kUniformTolerance * std::max(1.0, std::abs(r.t[i])) + 1e-3 * dt) {
      throw InputError(at + ": t is not uniformly sampled (at t = " + format_number(r.t[i]) + ")");
    }
  }
  double mean = 0.0;
  for (const double v : r.z) mean += v;
  mean /= double(r.z.size());
  std::vector<double> z(r.z.size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = r.z[i] - mean;

  const Spectrum s = energy_spectrum({z}, 1.0 / dt, {.hann = true, .resolution = kResolution});
  std::size_t peak = 1;
  for (std::size_t k = 2; k + 1 < s.energy.size(); ++k) {
    if (s.energy[k] > s.energy[peak]) peak = k;
  }
  double f_damped = s.frequency[peak];
  if (peak >= 1 && peak + 1 < s.energy.size() && s.energy[peak - 1] > 0 && s.energy[peak + 1] > 0) {
    const double a = std::log(s.energy[peak - 1]), b = std::log(s.energy[peak]),
                 c = std::log(s.energy[peak + 1]);
    const double offset = 0.5 * (a - c) / (a - 2 * b + c);
    if (std::isfinite(offset) && std::abs(offset) < 1.0) f_damped += offset * s.resolution;
  }

  // Logarithmic decrement from the positive peaks of the free decay, after the largest one.
  const auto largest = std::max_element(z.begin(), z.end()) - z.begin();
  const double threshold = kPeakShare * z[size_t(largest)];
  double st = 0, sy = 0, stt = 0, sty = 0;
  int n = 0;
  for (std::size_t i = std::size_t(std::max<long>(1, largest)); i + 1 < z.size(); ++i) {
    if (z[i] > z[i - 1] && z[i] >= z[i + 1] && z[i] > threshold) {
      const double t = r.t[i], y = std::log(z[i]);
      st += t;
      sy += y;
      stt += t * t;
      sty += t * y;
      ++n;
    }
  }
  if (n < 3)
    throw InputError(at + ": fewer than 3 decaying peaks above 5% of the largest: no free decay to fit");
  const double slope = (n * sty - st * sy) / (n * stt - st * st);
  const double sigma = -slope;  // ζ·ω_n
  if (!(sigma > 0.0)) throw InputError(at + ": the oscillation does not decay");
  const double omega_d = 2 * std::numbers::pi * f_damped;
  const double zeta = sigma / std::sqrt(sigma * sigma + omega_d * omega_d);
  return {f_damped / std::sqrt(1 - zeta * zeta), zeta};
}

}  // namespace

ModalEstimate identify_mode(const std::vector<ImpactRecord>& records) {
  if (records.empty()) throw InputError("no impact records");
  ModalEstimate sum;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const ModalEstimate e = identify_one(records[i], i);
    sum.frequency += e.frequency;
    sum.damping += e.damping;
  }
  return {sum.frequency / double(records.size()), sum.damping / double(records.size())};
}

}  // namespace takt
