#include "takt/profile/input_shaper.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "takt/error.hpp"

namespace takt {

std::string_view to_string(InputShaper::Kind kind) {
  return name_of(kShaperKinds, kind);
}

InputShaper::Kind parse_shaper_kind(std::string_view name, std::string_view field) {
  return choose(kShaperKinds, name, field);
}

namespace {

ShaperImpulses checked_impulses(const ShaperImpulses& r) {
  if (r.count < 2 || r.count > ShaperImpulses::kMaxCount) {
    throw InputError("shaper.times must hold 2 to 4 impulses (got " + std::to_string(r.count) + ")");
  }
  double sum = 0.0;
  for (int i = 0; i < r.count; ++i) {
    const double t = r.time[size_t(i)], a = r.amplitude[size_t(i)];
    if (!std::isfinite(t) || (i == 0 ? t != 0.0 : !(t > r.time[size_t(i - 1)]))) {
      throw InputError("shaper.times must start at 0 and increase (got " + format_number(t) + " at index " +
                       std::to_string(i) + ")");
    }
    if (!std::isfinite(a)) throw InputError("shaper.amplitudes must be finite numbers");
    sum += a;
  }
  if (!(std::abs(sum - 1.0) <= kImpulseSumTolerance))
    throw InputError("shaper.amplitudes must sum to 1 (got " + format_number(sum) + ")");
  return r;
}

}  // namespace

InputShaper impulse_shaper(const std::vector<double>& times, const std::vector<double>& amplitudes) {
  if (times.size() != amplitudes.size()) {
    throw InputError("shaper.amplitudes must hold one value per time (got " +
                     std::to_string(amplitudes.size()) + " amplitudes for " + std::to_string(times.size()) +
                     " times)");
  }
  if (times.size() < 2 || times.size() > size_t(ShaperImpulses::kMaxCount)) {
    throw InputError("shaper.times must hold 2 to 4 impulses (got " + std::to_string(times.size()) + ")");
  }
  InputShaper s;
  s.kind = InputShaper::Kind::kImpulses;
  s.impulses.count = int(times.size());
  std::copy(times.begin(), times.end(), s.impulses.time.begin());
  std::copy(amplitudes.begin(), amplitudes.end(), s.impulses.amplitude.begin());
  (void)shaper_impulses(s);  // validates
  return s;
}

ShaperImpulses shaper_impulses(const InputShaper& s) {
  if (s.kind == InputShaper::Kind::kImpulses) return checked_impulses(s.impulses);
  if (!std::isfinite(s.frequency) || s.frequency <= 0.0) {
    throw InputError("shaper.frequency must be a finite number > 0 Hz (got " + format_number(s.frequency) +
                     ")");
  }
  if (!std::isfinite(s.damping) || s.damping < 0.0 || s.damping >= 1.0) {
    throw InputError("shaper.damping must lie in [0, 1) (got " + format_number(s.damping) + ")");
  }
  if (!std::isfinite(s.tolerance) || s.tolerance < 0.0 || s.tolerance >= 1.0) {
    throw InputError("shaper.tolerance must lie in [0, 1) (got " + format_number(s.tolerance) + ")");
  }
  const double root = std::sqrt(1.0 - s.damping * s.damping);
  const double period = 1.0 / (s.frequency * root);  // damped period Td
  // Impulses spaced by a fraction q of Td decay by K = exp(−ζ·ω_n·q·Td) = exp(−2πζq/√(1−ζ²)) between
  // them; weighting the undamped solution by K^i makes it cancel the damped mode.
  auto decay = [&](double q) { return std::exp(-2.0 * std::numbers::pi * s.damping * q / root); };
  ShaperImpulses r;
  auto set = [&](std::initializer_list<double> weights, double spacing) {
    const double k = decay(spacing);
    double sum = 0.0;
    int i = 0;
    for (const double w : weights) {
      r.amplitude[size_t(i)] = w * std::pow(k, i);
      r.time[size_t(i)] = i * spacing * period;
      sum += r.amplitude[size_t(i)];
      ++i;
    }
    r.count = i;
    for (int j = 0; j < i; ++j) r.amplitude[size_t(j)] /= sum;
  };
  switch (s.kind) {
    case InputShaper::Kind::kZv:
      set({1.0, 1.0}, 0.5);
      break;
    case InputShaper::Kind::kZvd:
      set({1.0, 2.0, 1.0}, 0.5);
      break;
    case InputShaper::Kind::kEi:
      set({1.0 + s.tolerance, 2.0 * (1.0 - s.tolerance), 1.0 + s.tolerance}, 0.5);
      break;
    case InputShaper::Kind::kMzv:
      // Spacing 3/8 of a period: 1 + √2·e^{i3π/4} + e^{i3π/2} = 0.
      set({1.0, std::sqrt(2.0), 1.0}, 0.375);
      break;
    case InputShaper::Kind::kImpulses:
      break;  // returned above
  }
  return r;
}

}  // namespace takt
