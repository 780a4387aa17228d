#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "takt/choice.hpp"

namespace takt {

/// The impulse sequence: amplitudes summing to 1 at increasing times from 0.
struct ShaperImpulses {
  static constexpr int kMaxCount = 4;
  std::array<double, kMaxCount> amplitude{};
  std::array<double, kMaxCount> time{};  ///< [s]
  int count = 0;
  [[nodiscard]] double duration() const { return count > 0 ? time[size_t(count - 1)] : 0.0; }
  /// Does any impulse push backwards? Then the shaped profile may exceed its base's peaks.
  [[nodiscard]] bool has_negative() const {
    for (int i = 0; i < count; ++i) {
      if (amplitude[size_t(i)] < 0.0) return true;
    }
    return false;
  }
};

/// An input shaper: impulses whose sum cancels the residual vibration of one mode (beyond the paper).
/// The tuned kinds follow from a design frequency and damping; `impulses` is a general sequence of
/// two to four impulses given as they are (negative amplitudes allowed).
struct InputShaper {
  enum class Kind { kZv, kZvd, kEi, kMzv, kImpulses };
  Kind kind = Kind::kZv;
  double frequency = 0.0;   ///< the mode's natural frequency [Hz]
  double damping = 0.0;     ///< its damping ratio ζ
  double tolerance = 0.05;  ///< EI only: the residual vibration allowed at the design frequency
  ShaperImpulses impulses;  ///< kind impulses only: the sequence itself
};

/// The shaper kinds tuned to a frequency and damping, by their names in files.
inline constexpr Choices<InputShaper::Kind, 4> kTunedShaperKinds{{{"zv", InputShaper::Kind::kZv},
                                                                  {"zvd", InputShaper::Kind::kZvd},
                                                                  {"ei", InputShaper::Kind::kEi},
                                                                  {"mzv", InputShaper::Kind::kMzv}}};
/// Every shaper kind a profile spec takes.
inline constexpr Choices<InputShaper::Kind, 5> kShaperKinds{{{"zv", InputShaper::Kind::kZv},
                                                             {"zvd", InputShaper::Kind::kZvd},
                                                             {"ei", InputShaper::Kind::kEi},
                                                             {"mzv", InputShaper::Kind::kMzv},
                                                             {"impulses", InputShaper::Kind::kImpulses}}};

/// A general shaper's amplitudes must sum to 1 within this (a rest-to-rest move keeps its distance).
inline constexpr double kImpulseSumTolerance = 1e-9;

/// ZV [1, K]/(1+K) at (0, Td/2); ZVD [1, 2K, K²]/(1+K)² at (0, Td/2, Td); EI [(1+V), 2(1−V)K,
/// (1+V)K²] normalised at (0, Td/2, Td); MZV [1, √2·K, K²]/(…) at (0, 3Td/8, 3Td/4), with Td the
/// damped period and K the decay over one impulse spacing, so that each cancels the mode's residual
/// at its design frequency exactly (EI: to V). Throws InputError on a bad frequency, damping or V.
/// Kind impulses: the given sequence, checked (2…4 impulses, the first at 0, times increasing,
/// amplitudes finite and summing to 1).
[[nodiscard]] ShaperImpulses shaper_impulses(const InputShaper& shaper);

/// A general shaper (kind impulses) from its impulse times [s] and amplitudes: InputError unless
/// both hold as many values and shaper_impulses accepts them.
[[nodiscard]] InputShaper impulse_shaper(const std::vector<double>& times,
                                         const std::vector<double>& amplitudes);

/// "zv", "zvd", "ei", "mzv", "impulses".
[[nodiscard]] std::string_view to_string(InputShaper::Kind kind);

/// The kind a name gives; InputError "FIELD must be one of zv, zvd, ei, mzv, impulses (got …)" otherwise.
[[nodiscard]] InputShaper::Kind parse_shaper_kind(std::string_view name, std::string_view field);

}  // namespace takt
