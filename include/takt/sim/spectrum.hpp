#pragma once

#include <span>
#include <vector>

namespace takt {

/// A one-sided energy spectrum: energy density |X(f)|² at f = k·resolution, X the continuous-time
/// Fourier transform of the (windowed) signal approximated by its FFT times the sample interval.
/// One-sided: bins above 0 and below Nyquist count twice, so Σ energy·resolution = ∫ x² dt (Parseval).
struct Spectrum {
  double resolution = 0.0;        ///< [Hz]
  std::vector<double> frequency;  ///< [Hz]
  std::vector<double> energy;     ///< [signal² · s²]
};

/// Options for energy_spectrum.
/// How a profile's own spectrum is taken when nothing else is asked (`takt spectrum`, the study's
/// Table 7): the command sampled at 1 kHz, zero-padded to 0.01 Hz bins.
inline constexpr double kProfileSpectrumRate = 1000.0;      ///< [Hz]
inline constexpr double kProfileSpectrumResolution = 0.01;  ///< [Hz]

struct SpectrumOptions {
  bool hann = true;         ///< apply a Hann window to each segment (the paper: to each 500 ms record)
  double resolution = 0.0;  ///< zero-pad to at most this bin width [Hz]; 0: no padding beyond a power of 2
};

/// The energy spectrum of one or more records sampled at `rate` [Hz], each windowed, then
/// concatenated (the paper concatenates its 10 repeats), zero-padded to a power of two, and
/// transformed with Eigen's FFT (kissfft). Throws InputError on an empty record or a bad rate.
[[nodiscard]] Spectrum energy_spectrum(const std::vector<std::vector<double>>& records, double rate,
                                       const SpectrumOptions& options = {});

/// Energy in [f1, f2] by a Riemann sum over the bins inside it: Σ energy·resolution.
[[nodiscard]] double band_energy(const Spectrum& spectrum, double f1, double f2);

}  // namespace takt
