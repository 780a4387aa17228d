#include "takt/profile/sampling.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include "takt/error.hpp"

namespace takt {

std::size_t sample_count(const Profile& profile, double rate, std::string_view field) {
  return sample_count(profile.duration(), rate, field);
}

std::size_t sample_count(double duration, double rate, std::string_view field) {
  if (!std::isfinite(rate) || rate <= 0.0) {
    throw InputError(std::string(field) + " must be a finite number > 0 Hz (got " + format_number(rate) +
                     ")");
  }
  if (!(duration * rate < 1e15)) return SIZE_MAX;
  // The first k with k/rate ≥ T, found by the same division for_each_sample uses, so that the two
  // agree even when T·rate falls on an integer.
  auto k = static_cast<long long>(std::max(0.0, std::floor(duration * rate) - 2));
  while (double(k) / rate < duration) ++k;
  return static_cast<std::size_t>(k) + 1;
}

std::vector<Sample> sample(const Profile& profile, double rate) {
  const std::size_t count = sample_count(profile, rate);
  if (double(count) > kMaxSamples) {
    throw InputError("rate " + format_number(rate) + " Hz gives " + format_number(double(count)) +
                     " samples for a " + format_number(profile.duration()) + " s move (at most " +
                     format_number(kMaxSamples) + ")");
  }
  std::vector<Sample> samples;
  samples.reserve(count);
  for_each_sample(profile, rate, [&](double t, const State& s) { samples.push_back({t, s}); });
  return samples;
}

}  // namespace takt
