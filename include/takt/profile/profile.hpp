#pragma once

#include <string_view>
#include <variant>

#include "takt/choice.hpp"
#include "takt/profile/bezier_profile.hpp"
#include "takt/profile/piecewise_jerk_profile.hpp"
#include "takt/profile/shaped_profile.hpp"
#include "takt/profile/state.hpp"

namespace takt {

/// The kinds of profile a spec can ask for.
enum class ProfileKind { kBezier, kSCurve, kTimeOptimal, kTrapezoid };

/// The kinds' names in a spec's `kind` key.
inline constexpr Choices<ProfileKind, 4> kProfileKinds{{{"bezier", ProfileKind::kBezier},
                                                        {"scurve", ProfileKind::kSCurve},
                                                        {"time-optimal", ProfileKind::kTimeOptimal},
                                                        {"trapezoid", ProfileKind::kTrapezoid}}};

/// Spec name of a kind: "bezier", "scurve", "time-optimal", "trapezoid".
[[nodiscard]] std::string_view to_string(ProfileKind kind);

/// Any 1-DoF move takt makes: rest to rest, or for a time-optimal profile with boundary states from
/// and to moving states. A value, cheap to share across threads.
class Profile {
 public:
  /// Per-loop state for evaluation in increasing time (one per sampling loop).
  using Hint = BezierProfile::Hint;

  explicit Profile(const BezierProfile& bezier) : kind_(ProfileKind::kBezier), impl_(bezier) {}
  Profile(ProfileKind kind, PiecewiseJerkProfile piecewise) : kind_(kind), impl_(piecewise) {}
  /// A shaped profile keeps its base's kind.
  explicit Profile(const ShapedProfile& shaped) : kind_(shaped.base().kind()), impl_(shaped) {}

  [[nodiscard]] ProfileKind kind() const { return kind_; }
  [[nodiscard]] double duration() const;  ///< travel time [s]
  [[nodiscard]] double distance() const;  ///< [unit]
  /// The state at the start (position 0) and at the end (position distance()), their jerks 0: at
  /// rest but for a profile with boundary states.
  [[nodiscard]] State start_state() const;
  [[nodiscard]] State end_state() const;
  /// Does the move start and end at rest? (Only a time-optimal profile with boundary states does not.)
  [[nodiscard]] bool rest_to_rest() const {
    const PiecewiseJerkProfile* p = piecewise();
    return p == nullptr || (!p->starts_moving() && !p->ends_moving());
  }

  /// State at time t [s] (random access).
  [[nodiscard]] State at(double t) const {
    if (const auto* b = bezier()) return b->at(t);
    if (const auto* p = piecewise()) return p->at(t);
    return std::get<ShapedProfile>(impl_).at(t);
  }
  /// State at time t [s], for evaluation in increasing time with one hint per sampling loop.
  [[nodiscard]] State at(double t, Hint& hint) const {
    if (const auto* b = bezier()) return b->at(t, hint);
    return at(t);
  }

  /// The Bezier form, or nullptr for the other kinds.
  [[nodiscard]] const BezierProfile* bezier() const { return std::get_if<BezierProfile>(&impl_); }
  /// The shaped form, or nullptr.
  [[nodiscard]] const ShapedProfile* shaped() const { return std::get_if<ShapedProfile>(&impl_); }
  /// The constant-jerk form, or nullptr for a Bezier profile.
  [[nodiscard]] const PiecewiseJerkProfile* piecewise() const {
    return std::get_if<PiecewiseJerkProfile>(&impl_);
  }

 private:
  ProfileKind kind_;
  std::variant<BezierProfile, PiecewiseJerkProfile, ShapedProfile> impl_;
};

}  // namespace takt
