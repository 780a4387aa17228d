#pragma once

#include <memory>

#include "takt/profile/input_shaper.hpp"
#include "takt/profile/state.hpp"

namespace takt {

class Profile;

/// A profile convolved with an input shaper's impulses: Σ Aᵢ·p(t − tᵢ). It stays rest-to-rest,
/// covers the same distance (Σ Aᵢ = 1) and lasts the shaper's duration longer.
class ShapedProfile {
 public:
  ShapedProfile(std::shared_ptr<const Profile> base, const InputShaper& shaper);

  [[nodiscard]] double duration() const { return duration_; }
  [[nodiscard]] double distance() const;
  [[nodiscard]] State at(double t) const;
  [[nodiscard]] const Profile& base() const { return *base_; }
  [[nodiscard]] const InputShaper& shaper() const { return shaper_; }
  [[nodiscard]] const ShaperImpulses& impulses() const { return impulses_; }

 private:
  std::shared_ptr<const Profile> base_;
  InputShaper shaper_;
  ShaperImpulses impulses_;
  double duration_ = 0.0;
};

}  // namespace takt
