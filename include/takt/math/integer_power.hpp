#pragma once

namespace takt {

/// xⁿ for n ≥ 0 by repeated squaring: at most 2·log₂ n multiplications, each rounded once, where
/// std::pow costs a logarithm and an exponential.
constexpr double integer_power(double x, int n) {
  double result = 1.0;
  for (; n > 0; n >>= 1, x *= x) {
    if (n & 1) result *= x;
  }
  return result;
}

}  // namespace takt
