#pragma once

#include <cstdlib>
#include <string>

namespace takt::test {

/// Random cases per property: TAKT_RANDOM_CASES, 50000 by default (CI's random stage sets 10⁶).
inline int random_cases() {
  constexpr int kDefaultCases = 50000;
  const char* text = std::getenv("TAKT_RANDOM_CASES");
  if (text == nullptr || *text == '\0') return kDefaultCases;
  return std::max(1, std::atoi(text));
}

}  // namespace takt::test
