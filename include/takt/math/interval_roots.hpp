#pragma once

#include <vector>

#include "takt/math/polynomial.hpp"

namespace takt {

/// The real roots of p that lie in [lo, hi], ascending, each polished by Newton's method.
///
/// Near-real root pairs (a double root split by rounding) are kept as candidates: callers use the
/// roots to locate extrema, where an extra candidate costs nothing and a missed one is wrong.
/// A polynomial that vanishes identically has no isolated roots and yields none.
[[nodiscard]] std::vector<double> interval_roots(const Polynomial& p, double lo, double hi);

}  // namespace takt
