#pragma once

#include <array>

namespace takt {

/// Real roots of a polynomial of degree ≤ 4 in one interval, ascending, held without allocating.
struct SmallRoots {
  std::array<double, 4> values{};
  int count = 0;

  [[nodiscard]] const double* begin() const { return values.data(); }
  [[nodiscard]] const double* end() const { return values.data() + count; }
};

/// The real roots of c[0] + c[1]·x + … + c[4]·x⁴ in [lo, hi]. The derivatives' roots split the
/// interval into monotone pieces (closed form at degree 2, then recursively), and each piece whose
/// ends differ in sign holds one root, found by Newton's method kept inside its bracket. A touching
/// (double) root, where the value at a turning point vanishes to rounding, is returned once. A
/// leading term negligible beside the others on the interval lowers the degree.
[[nodiscard]] SmallRoots real_roots_in(const std::array<double, 5>& c, double lo, double hi);

}  // namespace takt
