#include "uddu_candidates.hpp"

#include <algorithm>
#include <cmath>

#include "takt/math/small_roots.hpp"

namespace takt::detail {
namespace {

// The equations below come from integrating the seven phases; docs/method.md ("Motion from any
// state") derives them. With one acceleration peak held, the distance is a quartic in the other
// peak's fall s = j·t₂; with none held the velocity ties the peaks (a₁² − a₃² = K) and the distance
// is a quartic in s = a₁ − a₃.

// A span's ends are widened by this share of the acceleration range (see allowed()).
constexpr double kSpanMargin = 1e-9;

double square(double x) {
  return x * x;
}
double cube(double x) {
  return x * x * x;
}

// a₁² − a₃² for the profile that holds neither peak: fixed by the velocity change alone.
double peak_balance(const Boundary& b, double j) {
  return j * (b.vf - b.v0) + 0.5 * (square(b.a0) - square(b.af));
}

// 24·a·j²·(distance covered − distance) at s = 0 when a peak is held at acceleration a: the constant
// term the three held cases share.
double held_constant(const Boundary& b, double a, double j) {
  return cube(b.af - a) * (3 * b.af + a) - cube(b.a0 - a) * (3 * b.a0 + a) +
         12 * j * (b.v0 * square(b.a0 - a) - b.vf * square(b.af - a)) +
         12 * j * j * (square(b.vf) - square(b.v0) - 2 * a * b.distance);
}

double covered(const Durations& t, const Boundary& b, double j) {
  double p = 0.0, v = b.v0, a = b.a0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double jerk = kPhaseJerkSigns[i] * j, dt = t[i];
    p += dt * (v + dt * (0.5 * a + dt * jerk / 6.0));
    v += dt * (a + 0.5 * dt * jerk);
    a += dt * jerk;
  }
  return p;
}

// Where a case's variable s may lie: [lo, hi] less the open interval `gap`, the spans widened by a
// rounding margin so that a root on a limit is not lost (the candidate check has the last word).
// Dropping what cannot hold a valid profile spares the root search most of its work.
struct Spans {
  std::array<std::array<double, 2>, 2> span{};
  int count = 0;
};

Spans allowed(double lo, double hi, double gap_lo, double gap_hi, double margin) {
  Spans out;
  lo -= margin;
  hi += margin;
  gap_lo += margin;
  gap_hi -= margin;
  if (!(gap_lo < gap_hi)) gap_lo = gap_hi = hi;  // no gap
  if (lo < std::min(hi, gap_lo)) out.span[size_t(out.count++)] = {lo, std::min(hi, gap_lo)};
  if (std::max(lo, gap_hi) < hi) out.span[size_t(out.count++)] = {std::max(lo, gap_hi), hi};
  return out;
}

// The margin of a span's ends [unit/s²]: rounding of the acceleration peaks.
double span_margin(const Bounds& l) {
  return kSpanMargin * (l.a_up - l.a_low);
}

// √x, or −1 when x < 0 (no real root: the quadratic constraint it comes from has no gap or reach).
double root_or_none(double x) {
  return x >= 0.0 ? std::sqrt(x) : -1.0;
}

// The profile that cruises at v_up: the rise to (v_up, 0) and the fall from it are each fixed by
// their velocity change, holding the peak at its limit when the change needs more; the cruise covers
// the rest of the distance.
void add_cruise(const Boundary& b, const Bounds& l, Candidates& out) {
  const double j = l.jerk;
  const double rise = j * (l.v_up - b.v0) + 0.5 * square(b.a0);
  const double fall = j * (l.v_up - b.vf) + 0.5 * square(b.af);
  if (rise < 0.0 || fall < 0.0) return;
  Durations t{};
  double a1 = std::sqrt(rise);
  if (a1 > l.a_up) {
    a1 = l.a_up;
    t[1] = (l.v_up - b.v0 - square(l.a_up) / j + 0.5 * square(b.a0) / j) / l.a_up;
  }
  double a3 = -std::sqrt(fall);
  if (a3 < l.a_low) {
    a3 = l.a_low;
    t[5] = (b.vf - l.v_up + square(l.a_low) / j - 0.5 * square(b.af) / j) / l.a_low;
  }
  t[0] = (a1 - b.a0) / j;
  t[2] = a1 / j;
  t[4] = -a3 / j;
  t[6] = (b.af - a3) / j;
  t[3] = (b.distance - covered(t, b, j)) / l.v_up;
  out.add(t);
}

// Both peaks held: the velocity ties the holds linearly and the distance is a quadratic in the
// first hold h.
void add_both_held(const Boundary& b, const Bounds& l, Candidates& out) {
  const double j = l.jerk, up = l.a_up, low = l.a_low;
  const double k = peak_balance(b, j);
  const double drop = up - low;
  const std::array<double, 5> c{
      held_constant(b, low, j) - 12 * square(drop) * (square(up) - square(b.a0) + 2 * j * b.v0),
      -12 * j * drop * (2 * square(up) - low * up - square(b.a0) + 2 * j * b.v0), -12 * up * j * j * drop,
      0.0, 0.0};
  const double longest_hold = (l.v_up - l.v_low) / up;
  for (const double h : real_roots_in(c, 0.0, longest_hold)) {
    Durations t{};
    t[0] = (up - b.a0) / j;
    t[1] = h;
    t[2] = drop / j;
    t[5] = (k + square(low) - square(up) - up * h * j) / (low * j);
    t[6] = (b.af - low) / j;
    out.add(t);
  }
}

// The first peak held at a_up; s = a_up − a₃.
void add_first_held(const Boundary& b, const Bounds& l, double bound, Candidates& out) {
  const double j = l.jerk, up = l.a_up;
  const double k = peak_balance(b, j);
  const std::array<double, 5> c{held_constant(b, up, j) / 12, 0.0, square(up) - square(b.af) + 2 * j * b.vf,
                                -2 * up, 1.0};
  // The hold (s − a_up)² − (a_up² − K) must be ≥ 0; past a_up the fall crosses zero at the velocity
  // peak vf + (2a₃² − af²)/(2j), which must not pass v_up.
  const double gap = root_or_none(square(up) - k),
               reach = root_or_none(j * (l.v_up - b.vf) + 0.5 * square(b.af));
  // The duration, a_up·j·T = s² + K + a_up·(af − a0), grows with s: past `bound` nothing is gained.
  const double shortest = root_or_none(up * j * bound - k - up * (b.af - b.a0));
  const double hi = std::min({up - l.a_low, up + std::max(reach, 0.0), shortest});
  const Spans spans = allowed(std::max(0.0, up - b.af), hi, up - gap, up + gap, span_margin(l));
  for (int i = 0; i < spans.count; ++i) {
    for (const double s : real_roots_in(c, spans.span[size_t(i)][0], spans.span[size_t(i)][1])) {
      Durations t{};
      t[0] = (up - b.a0) / j;
      t[1] = (s * s - 2 * up * s + k) / (up * j);
      t[2] = s / j;
      t[6] = (b.af - up + s) / j;
      out.add(t);
    }
  }
}

// The second peak held at a_low; s = a₁ − a_low.
void add_second_held(const Boundary& b, const Bounds& l, double bound, Candidates& out) {
  const double j = l.jerk, low = l.a_low;
  const double k = peak_balance(b, j);
  const std::array<double, 5> c{-held_constant(b, low, j) / 12, 0.0,
                                square(low) - square(b.a0) + 2 * j * b.v0, 2 * low, 1.0};
  // The hold (s + a_low)² − (a_low² + K) must be ≥ 0; past −a_low the fall crosses zero at the
  // velocity peak v0 + (2a₁² − a0²)/(2j), which must not pass v_up.
  const double gap = root_or_none(square(low) + k),
               reach = root_or_none(j * (l.v_up - b.v0) + 0.5 * square(b.a0));
  // The duration, a_low·j·T = K + a_low·(af − a0) − s², grows with s: past `bound` nothing is gained.
  const double shortest = root_or_none(k + low * (b.af - b.a0) - low * j * bound);
  const double hi = std::min({l.a_up - low, -low + std::max(reach, 0.0), shortest});
  const Spans spans = allowed(std::max(0.0, b.a0 - low), hi, -low - gap, -low + gap, span_margin(l));
  for (int i = 0; i < spans.count; ++i) {
    for (const double s : real_roots_in(c, spans.span[size_t(i)][0], spans.span[size_t(i)][1])) {
      Durations t{};
      t[0] = (low + s - b.a0) / j;
      t[2] = s / j;
      t[5] = (-s * s - 2 * low * s + k) / (low * j);
      t[6] = (b.af - low) / j;
      out.add(t);
    }
  }
}

// Neither peak held: a₁ = (s + K/s)/2 and a₃ = (K/s − s)/2.
void add_none_held(const Boundary& b, const Bounds& l, double bound, Candidates& out) {
  const double j = l.jerk;
  const double k = peak_balance(b, j);
  const std::array<double, 5> c{
      -k * k,
      -4.0 / 3.0 * (cube(b.af) - cube(b.a0) + 3 * j * (b.a0 * b.v0 - b.af * b.vf) + 3 * j * j * b.distance),
      2 * (2 * j * (b.v0 + b.vf) - square(b.a0) - square(b.af)), 0.0, 1.0};
  // a₁ ≤ a_up puts s within √(a_up² − K) of a_up, a₃ ≥ a_low within √(a_low² + K) of −a_low.
  const double below_up = root_or_none(square(l.a_up) - k), above_low = root_or_none(square(l.a_low) + k);
  if (below_up < 0.0 || above_low < 0.0) return;
  const double margin = span_margin(l);
  const double lo = std::max({0.0, l.a_up - below_up, -l.a_low - above_low}) - margin;
  // The duration j·T = 2s + af − a0 grows with s: past `bound` nothing is gained.
  const double shortest = 0.5 * (j * bound - b.af + b.a0);
  const double hi = std::min({l.a_up - l.a_low, l.a_up + below_up, -l.a_low + above_low, shortest}) + margin;
  for (const double s : real_roots_in(c, lo, hi)) {
    if (!(s > 0.0)) continue;
    const double a1 = 0.5 * (s + k / s), a3 = 0.5 * (k / s - s);
    Durations t{};
    t[0] = (a1 - b.a0) / j;
    t[2] = s / j;
    t[6] = (b.af - a3) / j;
    out.add(t);
  }
}

}  // namespace

Candidates closed_form_candidates(const Boundary& b, const Bounds& l) {
  Candidates out;
  out.add(Durations{});                                          // already there
  out.add(Durations{0, 0, 0, 0, 0, 0, (b.af - b.a0) / l.jerk});  // one jerk phase
  add_cruise(b, l, out);
  add_both_held(b, l, out);
  return out;
}

Candidates quartic_candidates(const Boundary& b, const Bounds& l, double bound) {
  Candidates out;
  add_first_held(b, l, bound, out);
  add_second_held(b, l, bound, out);
  add_none_held(b, l, bound, out);
  return out;
}

}  // namespace takt::detail
