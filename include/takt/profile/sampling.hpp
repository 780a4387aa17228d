#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "takt/io/trajectory_manifest.hpp"  // kMaxSamples
#include "takt/profile/profile.hpp"

namespace takt {

/// One row of a sampled move.
struct Sample {
  double time = 0.0;  ///< [s]
  State state;
};

/// Number of samples at `rate` [Hz]: t = k/rate for every k with k/rate < T, plus the end at T.
/// Throws InputError (naming `field`) unless rate is finite and > 0.
[[nodiscard]] std::size_t sample_count(const Profile& profile, double rate, std::string_view field = "rate");
/// The same for any move lasting `duration` [s] (SIZE_MAX when it would not fit in a count).
[[nodiscard]] std::size_t sample_count(double duration, double rate, std::string_view field = "rate");

/// Calls f(t, state) at t = k/rate in order for every k/rate < T (warm-started), then once at
/// exactly t = T with the move at its end state (at rest at its distance, or a boundary state's
/// velocity and acceleration there). Allocation-free.
template <class F>
void for_each_sample(const Profile& profile, double rate, F&& f) {
  const double duration = profile.duration();
  Profile::Hint hint;
  for (long long k = 0;; ++k) {
    const double t = double(k) / rate;  // not accumulated: no drift over long moves
    if (!(t < duration)) break;
    f(t, profile.at(t, hint));
  }
  f(duration, profile.end_state());
}

/// The samples of for_each_sample, collected. Throws InputError on a bad rate or more than
/// kMaxSamples samples.
[[nodiscard]] std::vector<Sample> sample(const Profile& profile, double rate);

}  // namespace takt
