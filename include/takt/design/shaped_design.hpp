#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "takt/choice.hpp"
#include "takt/design/bezier_design.hpp"
#include "takt/design/design_problem.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/profile/input_shaper.hpp"

namespace takt {

/// The shapers a design may compose its base profile with (`optimizer.shaper`).
enum class ShaperFamily { kNone, kZv, kZvd, kMzv, kEi, kImpulses, kAny };

inline constexpr Choices<ShaperFamily, 7> kShaperFamilies{{{"none", ShaperFamily::kNone},
                                                           {"zv", ShaperFamily::kZv},
                                                           {"zvd", ShaperFamily::kZvd},
                                                           {"mzv", ShaperFamily::kMzv},
                                                           {"ei", ShaperFamily::kEi},
                                                           {"impulses", ShaperFamily::kImpulses},
                                                           {"any", ShaperFamily::kAny}}};

/// Where a shaper's variables may go: its design frequency [Hz] and damping (the tuned kinds), and
/// for a general shaper the count of impulses and the mode period its spacings are shares of.
struct ShaperBox {
  double frequency_lo = 0.0;
  double frequency_hi = 0.0;
  double damping_lo = 0.0;
  double damping_hi = 0.0;
  double nominal_period = 0.0;  ///< [s] 1 / the first mode's frequency
  int impulses = 3;             ///< a general shaper's impulse count, 2…4
};

/// Without `[robust]`: design frequencies 0.5…1.5 × the first mode's, dampings 0…0.2. A general
/// shaper's spacings are 2 %…100 % of the mode's period, its amplitudes after the first −1…1 (the
/// first is what makes them sum to 1).
inline constexpr double kShaperFrequencyLow = 0.5;
inline constexpr double kShaperFrequencyHigh = 1.5;
inline constexpr double kShaperDampingHigh = 0.2;
/// EI's residual tolerance V, a variable of the `ei` and `any` families: 0 (ZVD) … 0.2.
inline constexpr double kEiToleranceHigh = 0.2;
inline constexpr double kImpulseSpacingLow = 0.02;
inline constexpr double kImpulseSpacingHigh = 1.0;
inline constexpr double kImpulseAmplitudeLow = -1.0;
inline constexpr double kImpulseAmplitudeHigh = 1.0;

/// The shaper box of a design on `robot`: within the `[robust]` ranges when given, the defaults
/// above otherwise. Throws InputError when the robot has no mode to shape for.
[[nodiscard]] ShaperBox shaper_box(const RobotModel& robot, const std::optional<RobustRange>& robust,
                                   int impulses);

/// A base family composed with a shaper (docs/design-spec.md, "Shaped designs"): x = the base's
/// variables, then the shaper's — (frequency, damping) for a tuned kind, and EI's tolerance V; (spacings,
/// amplitudes after the first) for a general shaper; for `any` a kind selector in [0, 6) (none, zv, zvd, mzv,
/// ei, impulses) followed by both. The base keeps its own constraints; a shaper with a negative impulse can
/// push the shaped profile past the base's peaks, so the slip limits are then checked on the shaped profile's
/// exact peaks (a rotation's √(α² + ω⁴) always). The objectives score the shaped profile.
class ShapedDesignProblem : public DesignProblem {
 public:
  /// `base` is scored without a settling objective (its figures and constraints only).
  ShapedDesignProblem(std::shared_ptr<const DesignProblem> base, ShaperFamily family, const ShaperBox& box,
                      const DesignLimits& limits, std::shared_ptr<const SettlingObjective> objective);

  [[nodiscard]] std::size_t dimension() const override;
  [[nodiscard]] std::pair<std::vector<double>, std::vector<double>> bounds() const override;
  [[nodiscard]] DesignEvaluation evaluate(const std::vector<double>& x) const override;
  [[nodiscard]] std::array<std::string, 2> objective_names() const override { return objective_->names(); }
  [[nodiscard]] Profile candidate_profile(const std::vector<double>& x) const override;
  [[nodiscard]] std::optional<MotionLimits> candidate_limits(const std::vector<double>& x) const override;

  /// The shaper x describes, or none (family none, or `any` selecting none). Throws InputError
  /// when its impulses are invalid.
  [[nodiscard]] std::optional<InputShaper> shaper(const std::vector<double>& x) const;
  /// The variables of a base design through `shaper` (none: unshaped), or none when the family
  /// cannot represent it. Values are clamped into the box.
  [[nodiscard]] std::optional<std::vector<double>> encode(const std::vector<double>& base_x,
                                                          const std::optional<InputShaper>& shaper) const;
  /// Names of the shaper's variables, after the base's (pareto.csv columns).
  [[nodiscard]] std::vector<std::string> shaper_variable_names() const;

  [[nodiscard]] const DesignProblem& base() const { return *base_; }
  [[nodiscard]] const std::shared_ptr<const DesignProblem>& base_shared() const { return base_; }
  [[nodiscard]] const ShaperBox& box() const { return box_; }
  [[nodiscard]] ShaperFamily family() const { return family_; }

 private:
  [[nodiscard]] std::vector<double> base_part(const std::vector<double>& x) const;
  [[nodiscard]] InputShaper tuned(InputShaper::Kind kind, const double* v) const;
  [[nodiscard]] InputShaper general(const double* v) const;
  [[nodiscard]] std::size_t tuned_offset() const;    // where (frequency, damping) start in x
  [[nodiscard]] std::size_t general_offset() const;  // where the spacings start
  [[nodiscard]] bool tunes_tolerance() const;        // EI's V is a variable (families ei, any)
  [[nodiscard]] std::size_t tuned_count() const;     // (frequency, damping[, tolerance]) or none

  std::shared_ptr<const DesignProblem> base_;
  ShaperFamily family_;
  ShaperBox box_;
  DesignLimits limits_;
  std::shared_ptr<const SettlingObjective> objective_;
};

}  // namespace takt
