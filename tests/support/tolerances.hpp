#pragma once

namespace takt::test {

/// Relative agreement of two double computations of the same value.
constexpr double kRoundoff = 1e-12;
/// The distance a move closes to, relative (the contract).
constexpr double kDistanceClosure = 1e-9;
/// Exact peak vs. a 10⁵-point dense sampling, relative.
constexpr double kDenseSampling = 1e-6;
/// Figures printed in the paper's tables to four decimals.
constexpr double kTableRounding = 5e-5;

}  // namespace takt::test
