// Motions of a given duration that rise and fall twice (docs/method.md, "Motions of a given
// duration"). In the frame where the first jerk is +j the motion is: jerk +j from a0 to the peak
// p1 (held at the limit A for h1 when p1 = A), −j down to the junction x, +j up to p2 (held for h2
// when p2 = A), −j down to af. Its duration and velocity change give, for each junction x,
//   p1 + p2 = S + x,  p1² + p2² = K + x²        (no hold; S = (jT + a0 + af)/2, K = jΔv + (a0² + af²)/2)
// so the peaks are (S + x ± √D)/2 with D = 2(K + x²) − (S + x)²; with one peak held the other is
// A − √α (α below); with both held x itself is fixed. The distance left is then a surd in x,
// squared out into a polynomial whose roots locate every junction, each refined on the distance
// itself.
#include "junction_family.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "takt/math/interval_roots.hpp"
#include "velocity_change.hpp"

namespace takt::detail {
namespace {

constexpr double kNoEntry = std::numeric_limits<double>::quiet_NaN();
// Peaks, holds and the junction may pass their bounds by this share of the acceleration range
// (or of the duration) from rounding.
constexpr double kBoundShare = 1e-10;
// The end is reached, and the velocity limits kept, to this share of their size.
constexpr double kEndShare = 1e-9;
// A junction is refined within this share of its range either side of the squared-out root.
constexpr double kPolishShare = 1e-6;

enum class Holds { kNone, kFirst, kSecond };

// The boundary and the limits seen from one direction: `sign` = −1 mirrors them so that the
// first jerk is positive.
struct Frame {
  double sign = 1.0;
  double v0 = 0.0, a0 = 0.0, distance = 0.0, vf = 0.0, af = 0.0;
  double a_up = 0.0, a_low = 0.0, j = 0.0;
  double duration = 0.0;
  [[nodiscard]] double dv() const { return vf - v0; }
  [[nodiscard]] double s() const { return 0.5 * (j * duration + a0 + af); }
  [[nodiscard]] double k() const { return j * dv() + 0.5 * (squared_value(a0) + squared_value(af)); }
};

Frame frame_of(double sign, const State& from, const State& target, const StateLimits& l, double duration) {
  return {sign,
          sign * from.velocity,
          sign * from.acceleration,
          sign * (target.position - from.position),
          sign * target.velocity,
          sign * target.acceleration,
          sign > 0 ? l.a_max : -l.a_min,
          sign > 0 ? l.a_min : -l.a_max,
          l.j_max,
          duration};
}

// The radicand of a case at junction x (a double or a polynomial in the piece's variable).
template <class Number>
Number radicand(const Frame& f, Holds h, const Number& x) {
  const double a = f.a_up;
  if (h == Holds::kNone) {
    const Number s = x + f.s() * 1.0;
    return 2.0 * (x * x + f.k() * 1.0) - s * s;
  }
  return x * x - (2.0 * a) * x +
         (2 * a * a + 0.5 * (squared_value(f.a0) + squared_value(f.af)) - a * (f.a0 + f.af) -
          f.j * a * f.duration + f.j * f.dv()) *
             1.0;
}

template <class Number>
struct Junction {
  Number x, p1, p2, hold1, hold2;
};

// The peaks and holds at junction x, given r = √radicand and the branch of the peaks' split.
template <class Number, class Constant>
Junction<Number> junction_of(const Frame& f, Holds h, const Number& x, const Number& r, double branch,
                             Constant c) {
  const double a = f.a_up, j = f.j;
  if (h == Holds::kNone) {
    const Number s = x + c(f.s());
    return {x, 0.5 * (s + branch * r), 0.5 * (s - branch * r), c(0.0), c(0.0)};
  }
  const Number other = c(a) - r;  // the peak not held
  if (h == Holds::kFirst) {
    const Number hold =
        c(f.duration) - (1.0 / j) * (c(2 * a - f.a0) - x) - (1.0 / j) * (2.0 * other - x - c(f.af));
    return {x, c(a), other, hold, c(0.0)};
  }
  const Number hold =
      c(f.duration) - (1.0 / j) * (2.0 * other - c(f.a0) - x) - (1.0 / j) * (c(2 * a - f.af) - x);
  return {x, other, c(a), c(0.0), hold};
}

// The distance left after the two changes of junction `m`.
template <class Number, class Constant>
Number distance_left(const Frame& f, const Junction<Number>& m, Constant c) {
  const ChangeForm<Number> first = integrated(c(f.v0), c(f.a0), m.x, 1.0, f.j, m.p1, m.hold1);
  const ChangeForm<Number> second = integrated(first.end_velocity, m.x, c(f.af), 1.0, f.j, m.p2, m.hold2);
  return c(f.distance) - first.distance - second.distance;
}

const auto kPlain = [](double v) { return v; };

Junction<double> junction_at(const Frame& f, Holds h, double branch, double x) {
  const double r = std::sqrt(std::max(0.0, radicand(f, h, x)));
  return junction_of(f, h, x, r, branch, kPlain);
}

double left_at(const Frame& f, Holds h, double branch, double x) {
  return distance_left(f, junction_at(f, h, branch, x), kPlain);
}

// The junctions of a case over [a_low, a_up] located by the squared-out distance's roots.
std::vector<double> located(const Frame& f, Holds h) {
  const double mid = 0.5 * (f.a_up + f.a_low), half = 0.5 * (f.a_up - f.a_low);
  const SmallPolynomial x(mid, half);
  const SmallPolynomial alpha = radicand(f, h, x);
  const auto c = [&](double v) { return Surd{SmallPolynomial(v), SmallPolynomial(), &alpha}; };
  const Surd sx{x, SmallPolynomial(), &alpha};
  const Surd r{SmallPolynomial(), SmallPolynomial(1.0), &alpha};
  const Surd left = distance_left(f, junction_of(f, h, sx, r, 1.0, c), c);
  std::vector<double> out;
  for (const double u : interval_roots(squared_out(left).to_polynomial(), -1.0, 1.0))
    out.push_back(mid + half * u);
  return out;
}

// The junction near a located one where the distance left is zero: a sign change nearby refined,
// else the located one when it is zero to rounding.
std::optional<double> polished(const Frame& f, Holds h, double branch, double x) {
  const double step = kPolishShare * (f.a_up - f.a_low);
  const double lo = std::max(f.a_low, x - step), hi = std::min(f.a_up, x + step);
  const auto left = [&](double v) { return left_at(f, h, branch, v); };
  const double at_lo = left(lo), at_hi = left(hi);
  if (at_lo * at_hi < 0.0) {
    std::uintmax_t iterations = kMaxSolveSteps;
    const auto [a, b] = boost::math::tools::toms748_solve(
        left, lo, hi, at_lo, at_hi, boost::math::tools::eps_tolerance<double>(kSolvedBits), iterations);
    return 0.5 * (a + b);
  }
  if (std::abs(left(x)) <= kEndShare * std::max(1.0, std::abs(f.distance))) return x;
  return std::nullopt;
}

// Every peak at or above its ends, no peak above the limit, no hold negative, the junction inside.
bool admissible(const Frame& f, const Junction<double>& m) {
  const double slack = kBoundShare * (f.a_up - f.a_low), time_slack = kBoundShare * std::max(1.0, f.duration);
  return m.p1 >= std::max(f.a0, m.x) - slack && m.p2 >= std::max(m.x, f.af) - slack &&
         m.p1 <= f.a_up + slack && m.p2 <= f.a_up + slack && m.x >= f.a_low - slack &&
         m.hold1 >= -time_slack && m.hold2 >= -time_slack;
}

MotionPhases phases_of(const Frame& f, const Junction<double>& m) {
  const double jerk = f.sign * f.j;
  const auto len = [](double d) { return std::max(0.0, d); };
  MotionPhases out;
  out.phases = {JerkPhase{len((m.p1 - f.a0) / f.j), jerk}, JerkPhase{len(m.hold1), 0.0},
                JerkPhase{len((m.p1 - m.x) / f.j), -jerk}, JerkPhase{0.0, 0.0},
                JerkPhase{len((m.p2 - m.x) / f.j), jerk},  JerkPhase{len(m.hold2), 0.0},
                JerkPhase{len((m.p2 - f.af) / f.j), -jerk}};
  out.entry.fill(kNoEntry);
  if (m.hold1 > 0.0) out.entry[1] = f.sign * f.a_up;
  if (m.hold2 > 0.0) out.entry[5] = f.sign * f.a_up;
  return out;
}

// The phases integrated from `from`: the target reached, and the velocity inside its limits from
// the first instant it is (a start after a brake may still be on its way back inside).
bool keeps_limits(const MotionPhases& m, const State& from, const State& target, const StateLimits& l) {
  const double v_slack = kEndShare * std::max(l.v_max, -l.v_min);
  const auto outside = [&](double v) { return v > l.v_max + v_slack || v < l.v_min - v_slack; };
  bool inside = !outside(from.velocity);
  double p = from.position, v = from.velocity, a = from.acceleration;
  for (const JerkPhase& phase : m.phases) {
    const double dt = phase.duration, jerk = phase.jerk;
    if (dt == 0.0) continue;
    const double a_end = a + dt * jerk;
    if (a * a_end < 0.0) {  // a turning point of the velocity within the phase
      const double turn = v - a * a / (2 * jerk);
      if (inside && outside(turn)) return false;
    }
    p += dt * (v + dt * (0.5 * a + dt * jerk / 6.0));
    v += dt * (a + 0.5 * dt * jerk);
    a = a_end;
    if (inside && outside(v)) return false;
    inside = inside || !outside(v);
  }
  const auto near = [](double x, double want) {
    return std::abs(x - want) <= kEndShare * std::max(1.0, std::abs(want));
  };
  return near(p, target.position) && near(v, target.velocity) && near(a, target.acceleration);
}

// Both peaks held: the duration and the velocity change fix the junction, x² − 2Ax + G/2 = 0, and
// the distance, affine in how the holds share their total, fixes the split.
std::optional<Junction<double>> both_held(const Frame& f) {
  const double a = f.a_up, j = f.j;
  const double g = 2 * j * f.dv() + 4 * a * a + squared_value(f.a0) + squared_value(f.af) -
                   2 * j * a * f.duration - 2 * a * (f.a0 + f.af);
  const double disc = a * a - 0.5 * g;
  if (disc < 0.0) return std::nullopt;
  const double x = a - std::sqrt(disc);
  const double total = f.duration - (4 * a - f.a0 - f.af - 2 * x) / j;
  if (!(total >= 0.0)) return std::nullopt;
  const auto left = [&](double first) {
    return distance_left(f, Junction<double>{x, a, a, first, total - first}, kPlain);
  };
  const double l0 = left(0.0), l1 = left(total);
  if (l0 * l1 > 0.0 || l0 == l1) return std::nullopt;
  const double first = std::clamp(total * l0 / (l0 - l1), 0.0, total);
  return Junction<double>{x, a, a, first, total - first};
}

}  // namespace

std::optional<MotionPhases> junction_motion(const State& from, const State& target, const StateLimits& limits,
                                            double duration) {
  const auto accept = [&](const Frame& f, const Junction<double>& m) -> std::optional<MotionPhases> {
    if (!admissible(f, m)) return std::nullopt;
    MotionPhases phases = phases_of(f, m);
    if (!keeps_limits(phases, from, target, limits)) return std::nullopt;
    return phases;
  };
  for (const double sign : {1.0, -1.0}) {
    const Frame f = frame_of(sign, from, target, limits, duration);
    for (const Holds h : {Holds::kNone, Holds::kFirst, Holds::kSecond}) {
      const std::vector<double> junctions = located(f, h);
      for (const double branch : {1.0, -1.0}) {
        if (h != Holds::kNone && branch < 0.0) continue;  // one peak held: a single branch
        for (const double x : junctions) {
          const std::optional<double> exact = polished(f, h, branch, x);
          if (!exact) continue;
          if (auto found = accept(f, junction_at(f, h, branch, *exact))) return found;
        }
      }
    }
    if (const auto m = both_held(f)) {
      if (auto found = accept(f, *m)) return found;
    }
  }
  return std::nullopt;
}

}  // namespace takt::detail
