#include "takt/sweep/sweep_cases.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace takt {
namespace {

constexpr int kCaseNameDigits = 4;
constexpr double kUnitFromBits = 0x1p-53;  // 53 random bits to a number in [0, 1)
constexpr int kDiscardedBits = 11;

std::vector<SweepCase> grid_cases(const SweepSpec& spec) {
  std::size_t total = 1;
  for (const SweepAxis& axis : spec.vary) total *= axis.values.size();
  std::vector<SweepCase> cases(total);
  for (std::size_t n = 0; n < total; ++n) {
    cases[n].index = int(n);
    std::size_t rest = n;
    cases[n].values.resize(spec.vary.size());
    for (std::size_t a = spec.vary.size(); a-- > 0;) {  // the last axis varies fastest
      const std::vector<SweepValue>& values = spec.vary[a].values;
      cases[n].values[a] = values[rest % values.size()];
      rest /= values.size();
    }
  }
  return cases;
}

// std::mt19937_64's sequence is fixed by the standard; the draws from it are written out here, so
// that every platform gives the same cases for a seed.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : engine_(seed) {}
  double unit() { return double(engine_() >> kDiscardedBits) * kUnitFromBits; }
  std::size_t below(std::size_t n) { return std::size_t(engine_() % n); }

 private:
  std::mt19937_64 engine_;
};

std::vector<SweepCase> latin_hypercube_cases(const SweepSpec& spec) {
  const auto n = std::size_t(spec.sampling.count);
  std::vector<SweepCase> cases(n);
  for (std::size_t i = 0; i < n; ++i) cases[i] = {int(i), std::vector<SweepValue>(spec.vary.size())};
  Draws draws(spec.sampling.seed);
  for (std::size_t a = 0; a < spec.vary.size(); ++a) {
    std::vector<std::size_t> strata(n);
    std::iota(strata.begin(), strata.end(), 0);
    for (std::size_t i = n; i-- > 1;) std::swap(strata[i], strata[draws.below(i + 1)]);  // Fisher-Yates
    const auto [lo, hi] = *spec.vary[a].range;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = lo + (hi - lo) * (double(strata[i]) + draws.unit()) / double(n);
      if (spec.vary[a].key.type == KeyType::kInteger) {
        cases[i].values[a] = std::clamp(std::llround(x), (long long)lo, (long long)hi);
      } else {
        cases[i].values[a] = x;
      }
    }
  }
  return cases;
}

}  // namespace

std::vector<SweepCase> sweep_cases(const SweepSpec& spec) {
  return spec.sampling.kind == SamplingKind::kGrid ? grid_cases(spec) : latin_hypercube_cases(spec);
}

std::string case_name(int index) {
  std::string digits = std::to_string(index);
  if (digits.size() < std::size_t(kCaseNameDigits)) digits.insert(0, kCaseNameDigits - digits.size(), '0');
  return digits;
}

}  // namespace takt
