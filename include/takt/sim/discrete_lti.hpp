#pragma once

#include <span>
#include <vector>

namespace takt {

/// A linear time-invariant system advanced by its exact discretisation over a fixed step.
///
/// Built from a continuous matrix M over (states, inputs): the first n rows are ẋ = A·x + B·w; the
/// last m rows give the inputs' own motion within a step (zero for a held input; a′ = j for an
/// acceleration ramping at jerk j). Then exp(M·dt) = [Φ Γ; 0 ·], and x ← Φ·x + Γ·w is exact.
class DiscreteLti {
 public:
  DiscreteLti() = default;
  /// `m` row-major, (n + inputs)² entries.
  DiscreteLti(std::span<const double> m, int states, int inputs, double dt);

  /// One step with the inputs at the step's start; returns the new state.
  std::span<const double> step(std::span<const double> inputs);
  [[nodiscard]] std::span<const double> state() const { return state_; }
  void reset();

 private:
  int n_ = 0;
  int m_ = 0;
  std::vector<double> phi_;    // n × n, row-major
  std::vector<double> gamma_;  // n × m, row-major
  std::vector<double> state_, next_;
};

}  // namespace takt
