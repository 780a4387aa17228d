#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "takt/cell/cycle.hpp"

namespace takt {

/// The activities as gantt.csv (docs/cell-spec.md): `resource,start,end,activity,wafer`, one row
/// each in the order given, the wafer empty for none.
[[nodiscard]] std::string gantt_csv(const std::vector<GanttActivity>& activities);

/// The activities as an SVG chart: one row per resource (the stations in the order they first
/// appear, the robot last), time across to `span`, each activity a bar coloured by its kind and
/// labelled with its wafer where it is wide enough.
[[nodiscard]] std::string gantt_svg(const std::vector<GanttActivity>& activities, double span,
                                    std::string_view title);

}  // namespace takt
