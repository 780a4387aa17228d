#include "takt/design/central_composite.hpp"

#include <cmath>
#include <string>

#include "takt/error.hpp"

namespace takt {

// More than ten factors is 1024 corners: not a design anyone runs by hand.
constexpr int kMaxFactors = 10;

void CentralCompositeDesign::validate() const {
  if (factors < 1 || factors > kMaxFactors) {
    throw InputError("factors must be from 1 to 10 (got " + std::to_string(factors) + ")");
  }
  if (!std::isfinite(alpha) || alpha <= 0.0) {
    throw InputError("alpha must be a finite number > 0 (got " + format_number(alpha) + ")");
  }
  if (centre_points < 0)
    throw InputError("centre_points must be >= 0 (got " + std::to_string(centre_points) + ")");
}

std::vector<std::vector<double>> CentralCompositeDesign::points() const {
  validate();
  const auto k = size_t(factors);
  std::vector<std::vector<double>> runs;
  for (size_t corner = 0; corner < (size_t(1) << k); ++corner) {
    std::vector<double> z(k);
    for (size_t i = 0; i < k; ++i) z[i] = (corner >> i) & 1 ? 1.0 : -1.0;
    runs.push_back(std::move(z));
  }
  for (size_t i = 0; i < k; ++i) {
    for (const double sign : {-1.0, 1.0}) {
      std::vector<double> z(k, 0.0);
      z[i] = sign * alpha;
      runs.push_back(std::move(z));
    }
  }
  for (int c = 0; c < centre_points; ++c) runs.emplace_back(k, 0.0);
  return runs;
}

}  // namespace takt
