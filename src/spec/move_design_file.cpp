#include "takt/spec/move_design_file.hpp"

#include <cmath>

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/spec/design_file.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt {
namespace {

constexpr std::string_view kDesignedKind = "time-optimal";

// A moving axis' drive limits; its `kind`, if given, must be the one kind designed.
MotionLimits read_drive(TomlReader axis) {
  if (axis.has("kind") && axis.string("kind") != kDesignedKind)
    throw InputError(axis.field("kind") +
                     " must be \"time-optimal\" in a move design (its limits are the variables)");
  const MotionLimits limits = read_limits(axis, kDesignedKind, true);
  try {
    validate(limits, true);
  } catch (const InputError& e) {
    throw InputError(axis.field("") + e.what());  // "axis.r." + "limits.jerk must be …"
  }
  axis.reject_unknown("in a move design", {"kind", "limits"});
  return limits;
}

MoveDesignSpec read_move_design_root(TomlReader& root) {
  if (root.string("kind") != "move") throw InputError("kind must be \"move\"");
  MoveDesignSpec spec;
  spec.start = read_polar_point(root, "start");
  spec.target = read_polar_point(root, "target");
  spec.wafer = read_slip_condition(root);
  if (auto axes = root.table("axis")) {
    for (const Axis a : kAllAxes) {
      auto axis = axes->table(to_string(a));
      // A still axis' table, if any, is not read: it has nothing to move.
      if (axis && spec.target[a] != spec.start[a]) spec.drive[a] = read_drive(*axis);
    }
    axes->reject_unknown("(an axis of a polar robot)", {"r", "theta", "z"});
  }
  if (auto opt = root.table("optimizer")) {
    read_optimizer_options(*opt, spec.optimizer);
    opt->reject_unknown("in a move design", {"population", "generations", "seed", "threads"});
  }
  root.reject_unknown("in a move design", {"kind", "start", "target", "wafer", "axis", "optimizer"});
  return spec;
}

}  // namespace

MoveDesignSpec parse_move_design_spec(std::string_view toml_text, std::string_view source) {
  return read_toml(toml_text, source, [](TomlReader& root) { return read_move_design_root(root); });
}

MoveDesignSpec load_move_design_spec(const std::filesystem::path& path) {
  return parse_move_design_spec(read_text_file(path), path.string());
}

}  // namespace takt
