#pragma once

#include <string>
#include <vector>

#include "takt/sweep/sweep_spec.hpp"

namespace takt {

/// One case of a sweep: its number and the value of each varied key (in the sweep's order).
struct SweepCase {
  int index = 0;
  std::vector<SweepValue> values;
};

/// The sweep's cases (docs/sweep-spec.md, "Sampling"): every combination of the axes' values, the
/// first axis varying slowest; or a latin hypercube of `sampling.count` cases over the ranges, each
/// range cut into that many equal strata and each stratum used once, drawn from the seed alone.
[[nodiscard]] std::vector<SweepCase> sweep_cases(const SweepSpec& spec);

/// The case's folder name under DIR/cases/: its number, four digits at least (0007).
[[nodiscard]] std::string case_name(int index);

}  // namespace takt
