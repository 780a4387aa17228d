#pragma once

#include <vector>

namespace takt {

/// A central composite design in coded units: the 2ᵏ corners (±1), 2k axial points (±α on one
/// factor), then the centre repeated (paper §2.2: k = 3, α = 1.4, 6 centres, 20 runs).
struct CentralCompositeDesign {
  int factors = 3;        ///< k
  double alpha = 1.4;     ///< axial distance in coded units
  int centre_points = 6;  ///< n₀

  /// Throws InputError unless 1 ≤ k ≤ 10, α > 0 and n₀ ≥ 0.
  void validate() const;
  /// The runs in the order above, each a row of k coded values.
  [[nodiscard]] std::vector<std::vector<double>> points() const;
};

/// A factor's coded unit: real value = centre + half_range·z.
struct CodedFactor {
  double centre = 0.0;
  double half_range = 1.0;
  [[nodiscard]] double real(double coded) const { return centre + half_range * coded; }
};

}  // namespace takt
