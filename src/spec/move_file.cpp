#include "takt/spec/move_file.hpp"

#include <cmath>
#include <stdexcept>

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/profile/synchronization.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt {
namespace {

constexpr std::string_view kMoveKind = "move";

}  // namespace

PolarPoint read_polar_point(TomlReader& root, std::string_view key) {
  auto table = root.table(key);
  if (!table)
    throw InputError(std::string(key) + " is missing (a [" + std::string(key) +
                     "] table with r, theta, z is required)");
  PolarPoint p;
  p[Axis::kR] = table->number("r");
  p[Axis::kTheta] = table->optional_number("theta").value_or(0.0);
  p[Axis::kZ] = table->optional_number("z").value_or(0.0);
  table->reject_unknown("", {"r", "theta", "z"});
  return p;
}

void read_end_state(TomlReader& root, std::string_view key, PolarPoint& point, EndRates& rates) {
  auto table = root.table(key);
  if (!table)
    throw InputError(std::string(key) + " is missing (a [" + std::string(key) +
                     "] table with r, theta, z is required)");
  std::vector<std::string> names;
  for (const Axis a : kAllAxes) {
    const std::string axis(to_string(a));
    point[a] = a == Axis::kR ? table->number("r") : table->optional_number(axis).value_or(0.0);
    rates.velocity[a] = table->optional_number(axis + "_velocity").value_or(0.0);
    rates.acceleration[a] = table->optional_number(axis + "_acceleration").value_or(0.0);
    for (const std::string& n : {axis, axis + "_velocity", axis + "_acceleration"}) names.push_back(n);
  }
  const std::vector<std::string_view> allowed(names.begin(), names.end());
  table->reject_unknown("", allowed);
}

SlipCondition read_slip_condition(TomlReader& root) {
  SlipCondition w;
  auto table = root.table("wafer");
  if (!table) return w;
  w.friction_coefficient = table->optional_number("friction_coefficient").value_or(w.friction_coefficient);
  w.safety_factor = table->optional_number("safety_factor").value_or(w.safety_factor);
  table->reject_unknown("", {"friction_coefficient", "safety_factor"});
  return w;
}

namespace {

// A moving axis' table: `offset`, then a profile spec's keys over |Δ| (a `distance` key is an error).
AxisSpec read_axis(TomlReader table, Axis a, double distance) {
  const double offset = table.optional_number("offset").value_or(0.0);
  if (table.has("distance"))
    throw InputError(table.field("distance") + " is not allowed in a move (the distance of " + axis_field(a) +
                     " is |target − start|)");
  try {
    SpecifiedProfile made = read_axis_profile(table, distance);
    return {std::move(made.profile), made.limits, offset};
  } catch (const InputError& e) {
    // The reader's own messages name the dotted key; the profile builders' name the key in the table.
    const std::string what = e.what();
    if (what.starts_with(table.field(""))) throw;
    throw InputError(axis_field(a) + ": " + what);
  }
}

// Does the axis move at an end of the move (a boundary state's velocity or acceleration)?
bool moving_at_an_end(const MoveSpec& spec, Axis a) {
  return spec.start_rates.velocity[a] != 0.0 || spec.start_rates.acceleration[a] != 0.0 ||
         spec.target_rates.velocity[a] != 0.0 || spec.target_rates.acceleration[a] != 0.0;
}

// A moving axis' table over |Δ|. An axis that moves only at the move's ends (Δ = 0) gives its
// limits alone: the move builds every axis from its boundary states, so its profile is read over a
// unit distance and never run.
PerAxis<std::optional<AxisSpec>> read_axes(TomlReader& root, const MoveSpec& spec) {
  PerAxis<std::optional<AxisSpec>> axes;
  auto table = root.table("axis");
  if (!table) return axes;
  for (const Axis a : kAllAxes) {
    const double distance = std::abs(spec.target[a] - spec.start[a]);
    auto axis = table->table(to_string(a));
    // A still axis' table, if any, is not read: it has nothing to move.
    if (axis && distance > 0.0) axes[a] = read_axis(*axis, a, distance);
    if (axis && distance == 0.0 && moving_at_an_end(spec, a)) axes[a] = read_axis(*axis, a, 1.0);
  }
  table->reject_unknown("(an axis of a polar robot)", {"r", "theta", "z"});
  return axes;
}

MoveSpec read_move_root(TomlReader& root) {
  if (root.string("kind") != kMoveKind) throw InputError("kind must be \"move\"");
  MoveSpec spec;
  if (root.has("sync")) spec.sync = root.choice("sync", kSyncs);
  read_end_state(root, "start", spec.start, spec.start_rates);
  read_end_state(root, "target", spec.target, spec.target_rates);
  spec.wafer = read_slip_condition(root);
  spec.axes = read_axes(root, spec);
  spec.duration_multiple = read_duration_multiple(root);
  root.reject_unknown("in a move file",
                      {"kind", "sync", "duration_multiple", "start", "target", "wafer", "axis"});
  return spec;
}

}  // namespace

bool is_move_text(std::string_view toml_text) {
  return toml_kind(toml_text) == kMoveKind;
}

MoveSpec read_move_spec(const toml::table& table, std::string_view source) {
  try {
    TomlReader root(table, "");
    return read_move_root(root);
  } catch (const InputError& e) {
    throw InputError(std::string(source) + ": " + e.what());
  }
}

MoveSpec parse_move_spec(std::string_view toml_text, std::string_view source) {
  return read_move_spec(parse_toml(toml_text, source), source);
}

Move make_move(const MoveSpec& spec, std::string_view source) {
  try {
    return Move(spec);
  } catch (const InputError& e) {
    throw InputError(std::string(source) + ": " + e.what());
  }
}

Move load_move(const std::filesystem::path& path) {
  return make_move(parse_move_spec(read_text_file(path), path.string()), path.string());
}

namespace {

std::string axis_table(Axis a, const AxisSpec& axis, bool with_offset) {
  if (!limit_driven(axis.profile.kind()) || !axis.limits || axis.profile.shaped())
    throw std::logic_error("format_move_spec writes limit-driven axes without a shaper only");
  const MotionLimits& l = *axis.limits;
  const std::string name = axis_field(a);
  std::string out = "[" + name + "]\nkind = \"" + std::string(to_string(axis.profile.kind())) + "\"\n";
  if (with_offset) out += "offset = " + format_number(axis.offset) + "\n";
  return out + format_limits_table(name + ".limits", l, axis.profile.kind() == ProfileKind::kTimeOptimal);
}

}  // namespace

std::string format_end_table(std::string_view name, const PolarPoint& p, const EndRates& rates) {
  std::string out = "[";
  out += name;
  out += "]\n";
  for (const Axis a : kAllAxes) out += std::string(to_string(a)) + " = " + format_number(p[a]) + "\n";
  for (const Axis a : kAllAxes) {
    const std::string axis(to_string(a));
    if (rates.velocity[a] != 0.0) out += axis + "_velocity = " + format_number(rates.velocity[a]) + "\n";
    if (rates.acceleration[a] != 0.0)
      out += axis + "_acceleration = " + format_number(rates.acceleration[a]) + "\n";
  }
  return out;
}

std::string format_move_spec(const MoveSpec& spec, std::string_view comment) {
  std::string out;
  if (!comment.empty()) out += "# " + std::string(comment) + "\n";
  out += "kind = \"move\"\nsync = \"" + std::string(name_of(kSyncs, spec.sync)) + "\"\n";
  if (spec.duration_multiple) out += "duration_multiple = " + format_number(*spec.duration_multiple) + "\n";
  out += format_end_table("start", spec.start, spec.start_rates) +
         format_end_table("target", spec.target, spec.target_rates);
  out += "[wafer]\nfriction_coefficient = " + format_number(spec.wafer.friction_coefficient) +
         "\nsafety_factor = " + format_number(spec.wafer.safety_factor) + "\n";
  for (const Axis a : kAllAxes) {
    if (spec.axes[a]) out += axis_table(a, *spec.axes[a], spec.sync == Sync::kNone);
  }
  return out;
}

}  // namespace takt
