#include "takt/spec/stop_motion.hpp"

#include <string>

#include "takt/error.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/path_file.hpp"

namespace takt {

StoppableMotion stoppable_motion(std::string_view text, std::string_view source,
                                 const std::optional<Cell>& cell) {
  const std::string where(source);
  if (cell && cell->linkage()) {
    throw InputError("--cell: a stop on a frog-leg or SCARA arm's motors is not modelled; give a polar cell");
  }
  StopLimits limits;
  if (is_move_text(text)) {
    const MoveSpec spec = parse_move_spec(text, source);
    const Move move = make_move(spec, source);
    for (const Axis a : kAllAxes) {
      if (cell) {
        limits[a] = cell->limits[a];
      } else if (spec.axes[a] && spec.axes[a]->limits) {
        limits[a] = spec.axes[a]->limits;
      } else if (spec.axes[a]) {
        throw InputError(where + ": axis." + std::string(name_of(kAxes, a)) +
                         " has no [limits] (a Bezier axis): give --cell for its drive limits");
      }
    }
    return {Path(move), limits};
  }
  if (is_path_text(text)) {
    if (!cell) throw InputError("--cell is required for a path file: its drive limits bound the stop");
    for (const Axis a : kAllAxes) limits[a] = cell->limits[a];
    return {make_path(parse_path_spec(text, source), source), limits};
  }
  throw InputError(where + ": kind must be \"move\" or \"path\"");
}

}  // namespace takt
