#include "takt/profile/profile.hpp"

namespace takt {

std::string_view to_string(ProfileKind kind) {
  switch (kind) {
    case ProfileKind::kBezier:
      return "bezier";
    case ProfileKind::kSCurve:
      return "scurve";
    case ProfileKind::kTimeOptimal:
      return "time-optimal";
    case ProfileKind::kTrapezoid:
      return "trapezoid";
  }
  return "unknown";
}

double Profile::duration() const {
  return std::visit([](const auto& p) { return p.duration(); }, impl_);
}

double Profile::distance() const {
  return std::visit([](const auto& p) { return p.distance(); }, impl_);
}

}  // namespace takt
