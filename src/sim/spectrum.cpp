#include "takt/sim/spectrum.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <unsupported/Eigen/FFT>

#include "takt/error.hpp"

namespace takt {
namespace {

// More than 2²⁶ bins is not a spectrum anyone reads: it is a mistaken resolution.
constexpr std::size_t kMaxBins = std::size_t(1) << 26;

}  // namespace

Spectrum energy_spectrum(const std::vector<std::vector<double>>& records, double rate,
                         const SpectrumOptions& options) {
  if (!std::isfinite(rate) || rate <= 0.0)
    throw InputError("rate must be a finite number > 0 Hz (got " + format_number(rate) + ")");
  if (!(std::isfinite(options.resolution) && options.resolution >= 0.0)) {
    throw InputError("resolution must be a finite number >= 0 Hz (got " + format_number(options.resolution) +
                     ")");
  }
  std::vector<double> signal;
  for (const auto& record : records) {
    if (record.empty()) throw InputError("a record to transform is empty");
    const std::size_t n = record.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double w = options.hann && n > 1
                           ? 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * double(i) / double(n - 1)))
                           : 1.0;
      signal.push_back(record[i] * w);
    }
  }
  if (signal.empty()) throw InputError("no records to transform");
  std::size_t n = 1;
  while (n < signal.size()) n <<= 1;
  if (options.resolution > 0.0) {
    while (rate / double(n) > options.resolution && n < kMaxBins) n <<= 1;
  }
  signal.resize(n, 0.0);
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> x;
  fft.fwd(x, signal);
  Spectrum s;
  s.resolution = rate / double(n);
  const double dt = 1.0 / rate;
  for (std::size_t k = 0; k <= n / 2; ++k) {
    const double magnitude = std::abs(x[k]) * dt;
    const double weight = (k == 0 || k == n / 2) ? 1.0 : 2.0;
    s.frequency.push_back(double(k) * s.resolution);
    s.energy.push_back(weight * magnitude * magnitude);
  }
  return s;
}

double band_energy(const Spectrum& spectrum, double f1, double f2) {
  if (!(f1 >= 0.0 && f2 > f1)) {
    throw InputError("the band must satisfy 0 <= f1 < f2 (got " + format_number(f1) + ":" +
                     format_number(f2) + ")");
  }
  double e = 0.0;
  for (std::size_t k = 0; k < spectrum.frequency.size(); ++k) {
    if (spectrum.frequency[k] >= f1 && spectrum.frequency[k] <= f2)
      e += spectrum.energy[k] * spectrum.resolution;
  }
  return e;
}

}  // namespace takt
