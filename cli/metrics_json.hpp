#pragma once

#include <nlohmann/json.hpp>

#include "takt/profile/profile.hpp"
#include "takt/sim/simulation.hpp"

namespace takt::cli {

/// A profile's exact figures with the keys of `takt evaluate` (an unbounded jerk is null).
nlohmann::ordered_json metrics_json(const Profile& profile);

/// A simulation's figures with the keys of `takt simulate` (an unsettled time is null).
nlohmann::ordered_json simulation_json(const SimulationResult& result);

/// A number, or null where JSON has none (NaN, ±inf).
nlohmann::ordered_json json_number(double value);

}  // namespace takt::cli
