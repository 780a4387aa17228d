#include "takt/profile/shaped_profile.hpp"

#include "takt/profile/profile.hpp"

namespace takt {

ShapedProfile::ShapedProfile(std::shared_ptr<const Profile> base, const InputShaper& shaper)
    : base_(std::move(base)), shaper_(shaper), impulses_(shaper_impulses(shaper)) {
  duration_ = base_->duration() + impulses_.duration();
}

double ShapedProfile::distance() const {
  return base_->distance();
}

State ShapedProfile::at(double t) const {
  if (!(t > 0.0)) return {};
  if (!(t < duration_)) return {distance(), 0.0, 0.0, 0.0};
  State sum;
  for (int i = 0; i < impulses_.count; ++i) {
    const double a = impulses_.amplitude[size_t(i)];
    const State s = base_->at(t - impulses_.time[size_t(i)]);
    sum.position += a * s.position;
    sum.velocity += a * s.velocity;
    sum.acceleration += a * s.acceleration;
    sum.jerk += a * s.jerk;
  }
  return sum;
}

}  // namespace takt
