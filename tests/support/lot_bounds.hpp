#pragma once
// A lot's makespan bound written out from its own legs (docs/cell-spec.md, "Lot"): one wafer rides at
// least the fastest leg of its kind between each two steps of the route and is processed at each.
#include <algorithm>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "takt/cell/cycle.hpp"

namespace takt::test {

/// One wafer's own route: the fastest leg of `kind` ("loaded", "carry") between each two steps, and
/// the processes of the steps between the route's ends.
inline double own_route_time(const Cell& cell, const std::vector<CycleLeg>& legs,
                             const std::vector<std::string>& route, std::string_view kind) {
  std::map<std::string, double> fastest;  // per step pair "from step > to step"
  for (const CycleLeg& leg : legs) {
    if (leg.kind != kind) continue;
    const std::string key = leg.leg.from.step_name() + ">" + leg.leg.to.step_name();
    fastest[key] =
        fastest.count(key) ? std::min(fastest[key], leg.designed.transfer_time) : leg.designed.transfer_time;
  }
  double out = 0.0;
  for (std::size_t i = 0; i + 1 < route.size(); ++i) out += fastest.at(route[i] + ">" + route[i + 1]);
  for (std::size_t i = 1; i + 1 < route.size(); ++i) out += cell.step(route[i], "")[0]->process_time;
  return out;
}

}  // namespace takt::test
