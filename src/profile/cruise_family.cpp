// The motions of a given duration (docs/method.md, "Motions of a given duration").
#include "cruise_family.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "takt/math/interval_roots.hpp"
#include "takt/math/polynomial.hpp"
#include "velocity_change.hpp"

namespace takt::detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A cruise may come out this far below zero from rounding [share of the motion's duration].
constexpr double kNegativeCruise = 1e-12;
// A distance left this small beside the motion's size is none: a zero of it that the cruise
// velocity only touches, or a motion that can stand still at its middle.
constexpr double kZeroShare = 1e-12;

// The velocity change by dv at a velocity v (the cruise's), in doubles.
struct Change {
  ChangeShape shape;
  double peak = 0.0;
  ChangeForm<double> form;
  [[nodiscard]] double duration() const { return form.rise + form.hold + form.fall; }
};

Change change(double vs, double dv, double from, double to, const StateLimits& l) {
  const ChangeShape s = shape_of(dv, from, to, l);
  const double ends = 0.5 * (squared_value(from) + squared_value(to));
  const double peak = s.held ? s.limit : s.sign * std::sqrt(std::max(0.0, s.sign * l.j_max * dv + ends));
  const double hold = s.held ? (dv - s.sign * (squared_value(s.limit) - ends) / l.j_max) / s.limit : 0.0;
  return {s, peak, integrated(vs, from, to, s.sign, l.j_max, peak, hold)};
}

// The same change's distance over a piece, as a surd in the piece's variable u (dv and vs linear
// in u); `alpha` receives the square root's radicand.
Surd change_surd(const SmallPolynomial& vs, const SmallPolynomial& dv, double from, double to,
                 const ChangeShape& s, const StateLimits& l, SmallPolynomial& alpha) {
  const double ends = 0.5 * (squared_value(from) + squared_value(to));
  const SmallPolynomial zero;
  alpha = s.sign * l.j_max * dv + SmallPolynomial(ends);
  const Surd peak =
      s.held ? Surd{SmallPolynomial(s.limit), zero, &alpha} : Surd{zero, SmallPolynomial(s.sign), &alpha};
  const Surd hold =
      s.held
          ? Surd{(1.0 / s.limit) * (dv - SmallPolynomial(s.sign * (squared_value(s.limit) - ends) / l.j_max)),
                 zero, &alpha}
          : Surd{zero, zero, &alpha};
  const auto fixed = [&](double a) { return Surd{SmallPolynomial(a), zero, &alpha}; };
  return integrated(Surd{vs, zero, &alpha}, fixed(from), fixed(to), s.sign, l.j_max, peak, hold).distance;
}

// A member of the family: the change to the cruise velocity v, the change from it to the target,
// and the distance left for the cruise between them.
struct Member {
  double v = 0.0;
  Change first, second;
  double left = 0.0;
  [[nodiscard]] double changes() const { return first.duration() + second.duration(); }
  [[nodiscard]] double scale() const {
    return std::max({1.0, std::abs(first.form.distance), std::abs(second.form.distance), std::abs(left)});
  }
};

class CruiseFamily {
 public:
  CruiseFamily(const State& from, const State& target, const StateLimits& l)
      : from_(from), target_(target), limits_(l), distance_(target.position - from.position) {}

  [[nodiscard]] Member at(double v) const {
    Member m{v, change(from_.velocity, v - from_.velocity, from_.acceleration, 0.0, limits_),
             change(v, target_.velocity - v, 0.0, target_.acceleration, limits_), 0.0};
    m.left = distance_ - m.first.form.distance - m.second.form.distance;
    return m;
  }
  [[nodiscard]] double left(double v) const { return at(v).left; }
  [[nodiscard]] double distance() const { return distance_; }

  // The allowed cruise velocities split where a change's shape switches, and at 0: within each
  // piece the distance left is one surd expression.
  [[nodiscard]] std::vector<double> breakpoints() const {
    const double j = limits_.j_max, v0 = from_.velocity, a0 = from_.acceleration;
    const double vf = target_.velocity, af = target_.acceleration;
    std::vector<double> out{limits_.v_min,
                            0.0,
                            limits_.v_max,
                            v0 + a0 * std::abs(a0) / (2 * j),
                            v0 + (squared_value(limits_.a_max) - 0.5 * squared_value(a0)) / j,
                            v0 - (squared_value(limits_.a_min) - 0.5 * squared_value(a0)) / j,
                            vf - af * std::abs(af) / (2 * j),
                            vf - (squared_value(limits_.a_max) - 0.5 * squared_value(af)) / j,
                            vf + (squared_value(limits_.a_min) - 0.5 * squared_value(af)) / j};
    for (double& v : out) v = std::clamp(v, limits_.v_min, limits_.v_max);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // The cruise velocities at which no distance is left (the motions without a cruise), ascending.
  [[nodiscard]] std::vector<double> zero_cruise_velocities() const {
    std::vector<double> roots;
    const std::vector<double> cuts = breakpoints();
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) add_roots(cuts[i], cuts[i + 1], roots);
    std::sort(roots.begin(), roots.end());
    roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
    return roots;
  }

 private:
  // The squared-out form of left = P + Q·√α + R·√β over the piece [lo, hi]: its roots in the
  // piece's variable include every root of left there.
  [[nodiscard]] SmallPolynomial squared_out(double lo, double hi) const {
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    const SmallPolynomial v(mid, half);
    const ChangeShape s1 = shape_of(mid - from_.velocity, from_.acceleration, 0.0, limits_);
    const ChangeShape s2 = shape_of(target_.velocity - mid, 0.0, target_.acceleration, limits_);
    SmallPolynomial alpha, beta;
    const Surd d1 = change_surd(SmallPolynomial(from_.velocity), v - SmallPolynomial(from_.velocity),
                                from_.acceleration, 0.0, s1, limits_, alpha);
    const Surd d2 =
        change_surd(v, SmallPolynomial(target_.velocity) - v, 0.0, target_.acceleration, s2, limits_, beta);
    const SmallPolynomial p = SmallPolynomial(distance_) - d1.p - d2.p;
    const SmallPolynomial& q = d1.q;  // signs do not matter once squared
    const SmallPolynomial& r = d2.q;
    if (q.vanishes() && r.vanishes()) return p;
    if (q.vanishes()) return p * p - r * r * beta;
    if (r.vanishes()) return p * p - q * q * alpha;
    const SmallPolynomial e = p * p + q * q * alpha - r * r * beta;
    return e * e - 4.0 * (p * p * q * q * alpha);
  }

  // The roots of left in [lo, hi]: the squared-out form's roots locate them, and each sign change
  // of left between those is refined on left itself (rounding in the squared form does not reach
  // the result); a candidate where left only touches zero is kept when it is zero to rounding.
  void add_roots(double lo, double hi, std::vector<double>& out) const {
    if (!(hi > lo)) return;
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    std::vector<double> points{lo};
    for (const double u : interval_roots(squared_out(lo, hi).to_polynomial(), -1.0, 1.0)) {
      points.push_back(0.5 * (points.back() + std::clamp(mid + half * u, lo, hi)));
      points.push_back(std::clamp(mid + half * u, lo, hi));
    }
    points.push_back(0.5 * (points.back() + hi));
    points.push_back(hi);
    std::vector<Member> at_points;
    for (const double v : points) at_points.push_back(at(v));
    for (std::size_t i = 0; i < at_points.size(); ++i) {
      const Member& m = at_points[i];
      if (std::abs(m.left) <= kZeroShare * m.scale()) out.push_back(m.v);
      if (i + 1 < at_points.size()) add_sign_change(m, at_points[i + 1], out);
    }
  }

  void add_sign_change(const Member& a, const Member& b, std::vector<double>& out) const {
    if (!(a.left * b.left < 0.0)) return;
    const auto f = [&](double v) { return left(v); };
    std::uintmax_t iterations = kMaxSolveSteps;
    const auto [lo, hi] = boost::math::tools::toms748_solve(
        f, a.v, b.v, a.left, b.left, boost::math::tools::eps_tolerance<double>(kSolvedBits), iterations);
    out.push_back(0.5 * (lo + hi));
  }

  State from_;
  State target_;
  StateLimits limits_;
  double distance_;
};

// The member's phases with its cruise of `cruise` [s].
MotionPhases phases_of(const Member& m, double cruise, double j) {
  MotionPhases out;
  const auto place = [&](const Change& c, std::size_t at) {
    const double jerk = c.shape.sign * j;
    out.phases[at] = {std::max(0.0, c.form.rise), jerk};
    out.phases[at + 1] = {std::max(0.0, c.form.hold), 0.0};
    out.phases[at + 2] = {std::max(0.0, c.form.fall), -jerk};
    out.entry[at] = kNaN;
    out.entry[at + 1] = c.shape.held ? c.peak : kNaN;
    out.entry[at + 2] = kNaN;
  };
  place(m.first, 0);
  out.phases[3] = {std::max(0.0, cruise), 0.0};
  place(m.second, 4);
  out.entry[3] = 0.0;  // the first change ends at zero acceleration exactly, and the second starts there
  out.entry[4] = 0.0;
  return out;
}

// A member lasting exactly `duration` on the allowed stretch [a, b] of cruise velocities: where
// v·(duration − changes) − left changes sign, the cruise takes up the rest.
std::optional<MotionPhases> exactly(const CruiseFamily& family, double a, double b, double duration,
                                    double j) {
  const auto excess = [&](double v) {
    const Member m = family.at(v);
    return v * (duration - m.changes()) - m.left;
  };
  const double ea = excess(a), eb = excess(b);
  if (ea * eb > 0.0) return std::nullopt;
  double v = ea == 0.0 ? a : b;
  if (ea != 0.0 && eb != 0.0) {
    std::uintmax_t iterations = kMaxSolveSteps;
    const auto [lo, hi] = boost::math::tools::toms748_solve(
        excess, a, b, ea, eb, boost::math::tools::eps_tolerance<double>(kSolvedBits), iterations);
    v = 0.5 * (lo + hi);
  }
  if (v == 0.0) return std::nullopt;
  const Member m = family.at(v);
  const double cruise = m.left / v;
  if (cruise < -kNegativeCruise * duration) return std::nullopt;
  return phases_of(m, cruise, j);
}

}  // namespace

std::optional<MotionPhases> cruise_motion_near(const State& from, const State& target,
                                               const StateLimits& limits, double duration, double nearest) {
  if (nearest == 0.0) return std::nullopt;
  const CruiseFamily family(from, target, limits);
  return exactly(family, std::min(0.0, nearest), std::max(0.0, nearest), duration, limits.j_max);
}

std::vector<double> zero_cruise_velocities(const State& from, const State& target,
                                           const StateLimits& limits) {
  return CruiseFamily(from, target, limits).zero_cruise_velocities();
}

std::optional<MotionPhases> cruise_motion(const State& from, const State& target, const StateLimits& limits,
                                          double duration, std::span<const double> zero_cruise) {
  const CruiseFamily family(from, target, limits);
  std::vector<double> points(zero_cruise.begin(), zero_cruise.end());
  points.insert(points.end(), {limits.v_min, 0.0, limits.v_max});
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  // Stretches between the points where the cruise is not negative; towards the target first, from
  // the fastest cruise (the one nearest the time-optimal motion).
  const bool forward = family.distance() >= 0.0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const std::size_t i = forward ? points.size() - 2 - k : k;
    const double a = points[i], b = points[i + 1], mid = 0.5 * (a + b);
    if (family.left(mid) / mid < 0.0) continue;
    if (auto found = exactly(family, a, b, duration, limits.j_max)) return found;
  }
  // Standing still between the changes takes any time.
  const Member still = family.at(0.0);
  if (std::abs(still.left) <= kZeroShare * still.scale() && duration >= still.changes())
    return phases_of(still, duration - still.changes(), limits.j_max);
  return std::nullopt;
}

std::optional<MotionPhases> shortest_cruise_motion_above(const State& from, const State& target,
                                                         const StateLimits& limits, double duration,
                                                         std::span<const double> zero_cruise) {
  // The ends of the stretches of allowed cruise velocities: the motions without a cruise, and those
  // that cruise at a velocity limit.
  const CruiseFamily family(from, target, limits);
  std::optional<Member> best;
  double best_duration = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Member& m, double cruise) {
    const double total = m.changes() + cruise;
    if (cruise >= 0.0 && total >= duration * (1.0 - kDurationRoundoff) && total < best_duration) {
      best = m;
      best_duration = total;
    }
  };
  for (const double v : zero_cruise) consider(family.at(v), 0.0);
  for (const double v : {limits.v_min, limits.v_max}) {
    const Member m = family.at(v);
    consider(m, m.left / v);
  }
  if (!best) return std::nullopt;
  return phases_of(*best, best_duration - best->changes(), limits.j_max);
}

}  // namespace takt::detail
