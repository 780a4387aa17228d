// libFuzzer target: the CSV readers (numeric tables of rsm fit, ilc-step and modal logs; the
// trajectory check of `takt check`; the cases of `takt solve`, each case solved) and the sidecar's
// JSON. Refusals must be InputError.
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "takt/error.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/io/trajectory_check.hpp"
#include "takt/io/trajectory_manifest.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/spec/solve_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)takt::parse_csv_table(text, "fuzz");
  } catch (const takt::InputError&) {
  }
  try {
    std::istringstream in(text);
    (void)takt::check_trajectory(in, "fuzz", std::nullopt, {.velocity = 1e3, .acceleration = 1e4});
  } catch (const takt::InputError&) {
  }
  try {
    (void)takt::parse_trajectory_manifest(text, "fuzz");
  } catch (const takt::InputError&) {
  }
  try {
    takt::SolveCasesReader cases(text, "fuzz");
    for (takt::SolveRow row; cases.next(row);) {
      try {
        if (row.error.empty())
          (void)takt::time_optimal_profile(row.input.start, row.input.target, row.input.limits);
      } catch (const takt::InputError&) {
      }
    }
  } catch (const takt::InputError&) {
  }
  return 0;
}
