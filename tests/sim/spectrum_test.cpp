#include "takt/sim/spectrum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace takt {
namespace {

using std::numbers::pi;

TEST(Spectrum, ParsevalHoldsWithoutWindow) {
  std::vector<double> x(3000);
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.01 * i * i) + 0.3 * std::cos(0.7 * i);
  const double rate = 1000.0;
  double time_energy = 0.0;
  for (const double v : x) time_energy += v * v / rate;
  const Spectrum s = energy_spectrum({x}, rate, {.hann = false});
  EXPECT_NEAR(band_energy(s, 0.0, rate / 2), time_energy, 1e-9 * time_energy);
}

TEST(Spectrum, RecoversASinesFrequencyAndAmplitude) {
  const double rate = 1000.0, f0 = 12.1, amplitude = 0.07, seconds = 5.0;
  std::vector<double> x(size_t(seconds * rate));
  for (size_t i = 0; i < x.size(); ++i) x[i] = amplitude * std::sin(2 * pi * f0 * i / rate);
  const Spectrum s = energy_spectrum({x}, rate, {.hann = true, .resolution = 0.01});
  const auto peak = std::max_element(s.energy.begin(), s.energy.end()) - s.energy.begin();
  EXPECT_NEAR(s.frequency[size_t(peak)], f0, s.resolution);
  // Hann's coherent gain is ½: |X(f0)| = A·T/4 at the peak of the one-sided spectrum (×2 weight).
  const double expected = 2 * std::pow(amplitude * seconds / 4, 2);
  EXPECT_NEAR(s.energy[size_t(peak)], expected, 0.01 * expected);
  // Nearly all the energy lies within ±1 Hz of the tone.
  EXPECT_GT(band_energy(s, f0 - 1, f0 + 1), 0.99 * band_energy(s, 0, rate / 2));
}

}  // namespace
}  // namespace takt
