#pragma once

#include <array>
#include <string_view>

#include "takt/choice.hpp"

namespace takt {

/// An input shaper: impulses whose sum cancels the residual vibration of one mode (beyond the paper).
struct InputShaper {
  enum class Kind { kZv, kZvd, kEi, kMzv };
  Kind kind = Kind::kZv;
  double frequency = 0.0;   ///< the mode's natural frequency [Hz]
  double damping = 0.0;     ///< its damping ratio ζ
  double tolerance = 0.05;  ///< EI only: the residual vibration allowed at the design frequency
};

/// The shaper kinds' names in files.
inline constexpr Choices<InputShaper::Kind, 4> kShaperKinds{{{"zv", InputShaper::Kind::kZv},
                                                             {"zvd", InputShaper::Kind::kZvd},
                                                             {"ei", InputShaper::Kind::kEi},
                                                             {"mzv", InputShaper::Kind::kMzv}}};

/// The impulse sequence: amplitudes summing to 1 at increasing times from 0.
struct ShaperImpulses {
  std::array<double, 4> amplitude{};
  std::array<double, 4> time{};  ///< [s]
  int count = 0;
  [[nodiscard]] double duration() const { return count > 0 ? time[size_t(count - 1)] : 0.0; }
};

/// ZV [1, K]/(1+K) at (0, Td/2); ZVD [1, 2K, K²]/(1+K)² at (0, Td/2, Td); EI [(1+V), 2(1−V)K,
/// (1+V)K²] normalised at (0, Td/2, Td); MZV [1, √2·K, K²]/(…) at (0, 3Td/8, 3Td/4), with Td the
/// damped period and K the decay over one impulse spacing, so that each cancels the mode's residual
/// at its design frequency exactly (EI: to V). Throws InputError on a bad frequency, damping or V.
[[nodiscard]] ShaperImpulses shaper_impulses(const InputShaper& shaper);

/// "zv", "zvd", "ei", "mzv".
[[nodiscard]] std::string_view to_string(InputShaper::Kind kind);

/// The kind a name gives; InputError "FIELD must be one of zv, zvd, ei, mzv (got …)" otherwise.
[[nodiscard]] InputShaper::Kind parse_shaper_kind(std::string_view name, std::string_view field);

}  // namespace takt
