#include "takt/sim/modal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "takt/error.hpp"

namespace takt {
namespace {

// Ten synthetic impacts of a 12.1 Hz, ζ = 0.02 mode at 2 kHz with noise at 1 % of the amplitude.
TEST(ModalIdentification, RecoversFrequencyAndDampingFromNoisyImpacts) {
  const double f = 12.1, zeta = 0.02, rate = 2000.0;
  const double wn = 2 * std::numbers::pi * f, wd = wn * std::sqrt(1 - zeta * zeta);
  std::mt19937_64 rng(6);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<ImpactRecord> records;
  for (int impact = 0; impact < 10; ++impact) {
    ImpactRecord r;
    const double amplitude = 0.8 + 0.05 * impact;
    for (int i = 0; i < int(4 * rate); ++i) {
      const double t = i / rate;
      r.t.push_back(t);
      r.z.push_back(amplitude * std::exp(-zeta * wn * t) * std::sin(wd * t) + noise(rng));
    }
    records.push_back(std::move(r));
  }
  const ModalEstimate e = identify_mode(records);
  EXPECT_NEAR(e.frequency, f, 0.002 * f);
  EXPECT_NEAR(e.damping, zeta, 0.1 * zeta);
}

TEST(ModalIdentification, RejectsRecordsItCannotUse) {
  ImpactRecord flat;
  for (int i = 0; i < 100; ++i) {
    flat.t.push_back(i * 0.001);
    flat.z.push_back(1.0);
  }
  EXPECT_THROW((void)identify_mode({flat}), InputError);
  ImpactRecord uneven = flat;
  uneven.t[50] += 0.0004;
  EXPECT_THROW((void)identify_mode({uneven}), InputError);
  EXPECT_THROW((void)identify_mode({}), InputError);
}

}  // namespace
}  // namespace takt
