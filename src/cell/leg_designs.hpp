#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cycle_schedule.hpp"
#include "takt/cell/cycle.hpp"

namespace takt {

/// The route's steps and their chambers. Throws InputError naming "--route" for an unknown step, a
/// route shorter than two, a step twice in a row or visited twice (the first may close the route).
[[nodiscard]] RouteSteps route_steps(const Cell& cell, const std::vector<std::string>& route);

/// The rounds after which every step's chambers have taken their turns: one wafer a round.
[[nodiscard]] int rounds_of(const RouteSteps& route);

/// Each distinct leg a cell's robot runs (its stations, load and turn) designed once, the first time
/// it is asked for; later runs of it are the same design, turned to where θ starts.
class LegDesigns {
 public:
  LegDesigns(const Cell& cell, const OptimizerOptions& o, const CycleProgress& progress)
      : cell_(cell), optimizer_(o), progress_(progress) {}

  /// The planned leg from θ = theta (the station's own angle when none).
  [[nodiscard]] CycleLeg leg(const PlannedLeg& p, std::optional<double> theta);
  [[nodiscard]] long long evaluations() const { return evaluations_; }

 private:
  static bool same_leg(const TransferLeg& a, const TransferLeg& b);

  const Cell& cell_;
  const OptimizerOptions& optimizer_;
  const CycleProgress& progress_;
  std::vector<CycleLeg> designed_;
  long long evaluations_ = 0;
};

/// The same leg from a start angle `delta` further on (a whole turn, or a rounding's worth): every
/// path it holds turned.
[[nodiscard]] CycleLeg turned_leg(CycleLeg leg, double delta);

/// The planned legs as `design(i, leg before)` gives leg i (none before the first), each starting
/// where the one before it left θ, back to back (start_time the sum of the legs before).
template <class Design>
[[nodiscard]] std::vector<CycleLeg> back_to_back(const std::vector<PlannedLeg>& planned, Design&& design) {
  std::vector<CycleLeg> legs;
  double t = 0.0;
  for (std::size_t i = 0; i < planned.size(); ++i) {
    CycleLeg leg = design(i, legs.empty() ? nullptr : &legs.back());
    leg.start_time = t;
    t += leg.designed.transfer_time;
    legs.push_back(std::move(leg));
  }
  return legs;
}

/// Where the leg before leaves θ: none before the first.
[[nodiscard]] inline std::optional<double> theta_after(const CycleLeg* before) {
  return before ? std::optional(before->leg.theta_target) : std::nullopt;
}

/// The planned legs as designed, each starting where the one before it left θ, back to back
/// (start_time the sum of the legs before).
[[nodiscard]] std::vector<CycleLeg> legs_in_order(const std::vector<PlannedLeg>& planned,
                                                  LegDesigns& designs);

}  // namespace takt
