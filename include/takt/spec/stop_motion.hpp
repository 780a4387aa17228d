#pragma once

#include <optional>
#include <string_view>

#include "takt/cell/cell.hpp"
#include "takt/coordinated/path.hpp"
#include "takt/coordinated/path_stop.hpp"

namespace takt {

/// A move or path file's motion with the limits a stop keeps (docs/move-spec.md, "takt stop").
struct StoppableMotion {
  Path path;
  StopLimits limits;
};

/// The motion of a move or path file's text and its stop limits: a move's own [limits] per axis, or
/// the cell's drive limits when `cell` is given (a path needs one). InputError naming `source`, the
/// axis, or `--cell` for a path without a cell, an axis without limits, or a frog-leg or SCARA cell
/// (its motors are not modelled for stops).
[[nodiscard]] StoppableMotion stoppable_motion(std::string_view text, std::string_view source,
                                               const std::optional<Cell>& cell);

}  // namespace takt
