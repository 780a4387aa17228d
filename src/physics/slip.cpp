#include "takt/physics/slip.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "takt/error.hpp"

namespace takt {
namespace {

// F_D/m is in m/s²; the thresholds are in the move's unit, mm.
constexpr double kMillimetresPerMetre = 1000.0;

// Tilts beyond this are not a drooping end effector but a wrong unit (radians given as degrees).
constexpr double kMaxTiltDeg = 10.0;

void require(bool ok, const char* field, const char* rule, double value) {
  if (!ok) throw InputError(std::string(field) + " must be " + rule + " (got " + format_number(value) + ")");
}

void check_common(double mu, double safety_factor, double gravity) {
  require(std::isfinite(mu) && mu > 0.0, "slip.friction_coefficient", "a finite number > 0", mu);
  require(std::isfinite(safety_factor) && safety_factor >= 1.0, "slip.safety_factor", "a finite number >= 1",
          safety_factor);
  require(std::isfinite(gravity) && gravity > 0.0, "gravity", "a finite number > 0", gravity);
}

}  // namespace

SlipLimits friction_slip_limits(double friction_coefficient, double safety_factor, double gravity) {
  check_common(friction_coefficient, safety_factor, gravity);
  const double a = friction_coefficient * gravity / safety_factor;
  return {a, a};
}

SlipLimits tilt_slip_limits(const Wafer& m, double safety_factor) {
  const double gravity = kStandardGravityMm;
  check_common(m.friction_coefficient, safety_factor, gravity);
  require(std::isfinite(m.tilt_accel_deg) && std::abs(m.tilt_accel_deg) <= kMaxTiltDeg, "slip.tilt_accel_deg",
          "a finite angle within ±10 degrees", m.tilt_accel_deg);
  require(std::isfinite(m.tilt_decel_deg) && std::abs(m.tilt_decel_deg) <= kMaxTiltDeg, "slip.tilt_decel_deg",
          "a finite angle within ±10 degrees", m.tilt_decel_deg);
  require(std::isfinite(m.mass) && m.mass > 0.0, "slip.wafer_mass", "a finite number > 0 kg", m.mass);
  require(std::isfinite(m.drag) && m.drag >= 0.0, "slip.drag", "a finite number >= 0 N", m.drag);
  const double mu = m.friction_coefficient;
  const double t1 = m.tilt_accel_deg * std::numbers::pi / 180.0;
  const double t2 = m.tilt_decel_deg * std::numbers::pi / 180.0;
  const double drag = m.drag / m.mass * kMillimetresPerMetre;
  const double denominator = std::cos(t1) - mu * std::sin(t1);
  require(denominator > 0.0, "slip.tilt_accel_deg", "small enough that cos θ1 > μ·sin θ1", m.tilt_accel_deg);
  const double a1 = gravity * (std::sin(t1) + mu * std::cos(t1)) / denominator + drag;
  const double a2 = gravity * (mu * std::cos(t2) - std::sin(t2)) / (std::cos(t2) + mu * std::sin(t2)) - drag;
  if (!(a2 > 0.0)) {
    throw InputError("slip: the wafer slides while decelerating at any rate (threshold " + format_number(a2) +
                     " <= 0): drag or tilt_decel_deg too large for friction_coefficient");
  }
  return {a1 / safety_factor, a2 / safety_factor};
}

}  // namespace takt
