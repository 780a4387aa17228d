#include "takt/profile/profile.hpp"

namespace takt {

std::string_view to_string(ProfileKind kind) {
  return name_of(kProfileKinds, kind);
}

double Profile::duration() const {
  return std::visit([](const auto& p) { return p.duration(); }, impl_);
}

double Profile::distance() const {
  return std::visit([](const auto& p) { return p.distance(); }, impl_);
}

State Profile::start_state() const {
  if (const auto* p = piecewise()) return p->start_state();
  return {};
}

State Profile::end_state() const {
  if (const auto* p = piecewise()) return p->end_state();
  return {distance(), 0.0, 0.0, 0.0};
}

}  // namespace takt
