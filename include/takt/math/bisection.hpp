#pragma once

namespace takt {

/// An interval [lo, hi] known to hold a crossing: the predicate is true at lo and false at hi.
struct Bracket {
  double lo = 0.0;
  double hi = 0.0;
};

/// Halves a bracket until it is no wider than `width` or `max_halvings` halvings are done: each step
/// evaluates `lo_side` at the midpoint and keeps the half whose ends still disagree. The midpoint is
/// (lo + hi)/2 and the stopping rule `hi − lo > width` is checked before each halving, so a caller's
/// iterates are reproducible to the bit. Monotone predicates (a decaying envelope above a band, a
/// derivative's sign) make this a root finder that cannot fail.
template <class LoSide>
[[nodiscard]] Bracket bisect(Bracket bracket, LoSide&& lo_side, int max_halvings, double width) {
  for (int i = 0; i < max_halvings && bracket.hi - bracket.lo > width; ++i) {
    const double mid = 0.5 * (bracket.lo + bracket.hi);
    (lo_side(mid) ? bracket.lo : bracket.hi) = mid;
  }
  return bracket;
}

}  // namespace takt
