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

}  // namespace takt
