#include "takt/spec/path_file.hpp"

#include <cmath>
#include <stdexcept>

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/profile/synchronization.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt {
namespace {

constexpr std::string_view kPathKind = "path";

// One [[axis.X.segment]]: its target, its start time (the previous segment's end when absent), and
// a profile spec's keys over |target − from|.
PathSegmentSpec read_segment(TomlReader& table, double from, double previous_end) {
  const double target = table.number("target");
  const double start_time = table.optional_number("start_time").value_or(previous_end);
  const double distance = std::abs(target - from);
  if (distance == 0.0)
    throw InputError(table.field("target") + " equals the axis' position before it (" + format_number(from) +
                     "): a segment must move");
  try {
    SpecifiedProfile made = read_segment_profile(table, distance);
    return {target, start_time, std::move(made.profile), made.limits};
  } catch (const InputError& e) {
    // The reader's messages name the dotted key; the profile builders' name the key in the table.
    const std::string what = e.what();
    const std::string field = table.field("");
    if (what.find(field) != std::string::npos) throw;
    throw InputError(field.substr(0, field.size() - 1) + ": " + what);
  }
}

std::vector<PathSegmentSpec> read_segments(TomlReader& axis, double from) {
  std::vector<PathSegmentSpec> out;
  double end = 0.0;
  constexpr std::string_view kContext = "(a path axis holds [[segment]] tables)";
  if (!axis.has("segment")) axis.reject_unknown(kContext, {"segment"});  // a stray key is the likelier fault
  for (TomlReader segment : axis.tables("segment")) {
    out.push_back(read_segment(segment, from, end));
    from = out.back().target;
    end = out.back().start_time + out.back().profile.duration();
  }
  axis.reject_unknown(kContext, {"segment"});
  return out;
}

PathSpec read_path_root(TomlReader& root) {
  if (root.string("kind") != kPathKind) throw InputError("kind must be \"path\"");
  PathSpec spec;
  spec.start = read_polar_point(root, "start");
  spec.wafer = read_slip_condition(root);
  if (auto axes = root.table("axis")) {
    for (const Axis a : kAllAxes) {
      if (auto axis = axes->table(to_string(a))) spec.axes[a] = read_segments(*axis, spec.start[a]);
    }
    axes->reject_unknown("(an axis of a polar robot)", {"r", "theta", "z"});
  }
  root.reject_unknown("in a path file", {"kind", "start", "wafer", "axis"});
  return spec;
}

std::string segment_table(const std::string& axis, const PathSegmentSpec& s) {
  if (!limit_driven(s.profile.kind()) || !s.limits || s.profile.shaped())
    throw std::logic_error("format_path_spec writes limit-driven segments without a shaper only");
  const MotionLimits& l = *s.limits;
  const std::string name = axis + ".segment";
  std::string out = "[[" + name + "]]\ntarget = " + format_number(s.target) +
                    "\nstart_time = " + format_number(s.start_time) + "\nkind = \"" +
                    std::string(to_string(s.profile.kind())) + "\"\n";
  return out + format_limits_table(name + ".limits", l, s.profile.kind() == ProfileKind::kTimeOptimal);
}

}  // namespace

bool is_path_text(std::string_view toml_text) {
  return toml_kind(toml_text) == kPathKind;
}

PathSpec read_path_spec(const toml::table& table, std::string_view source) {
  try {
    TomlReader root(table, "");
    return read_path_root(root);
  } catch (const InputError& e) {
    throw InputError(std::string(source) + ": " + e.what());
  }
}

PathSpec parse_path_spec(std::string_view toml_text, std::string_view source) {
  return read_path_spec(parse_toml(toml_text, source), source);
}

Path make_path(const PathSpec& spec, std::string_view source) {
  try {
    return Path(spec);
  } catch (const InputError& e) {
    throw InputError(std::string(source) + ": " + e.what());
  }
}

Path load_path(const std::filesystem::path& path) {
  return make_path(parse_path_spec(read_text_file(path), path.string()), path.string());
}

std::string format_path_spec(const PathSpec& spec, std::string_view comment) {
  std::string out;
  if (!comment.empty()) out += "# " + std::string(comment) + "\n";
  out += "kind = \"path\"\n[start]\n";
  for (const Axis a : kAllAxes)
    out += std::string(to_string(a)) + " = " + format_number(spec.start[a]) + "\n";
  out += "[wafer]\nfriction_coefficient = " + format_number(spec.wafer.friction_coefficient) +
         "\nsafety_factor = " + format_number(spec.wafer.safety_factor) + "\n";
  for (const Axis a : kAllAxes) {
    for (const PathSegmentSpec& s : spec.axes[a]) out += segment_table(axis_field(a), s);
  }
  return out;
}

std::string format_blade_path_spec(const BladePaths& paths, std::string_view comment) {
  std::string out;
  if (!comment.empty()) out += "# " + std::string(comment) + "\n";
  out += "kind = \"path\"\n[start]\nr_A = " + format_number(paths.a.start[Axis::kR]) +
         "\nr_B = " + format_number(paths.b.start[Axis::kR]) +
         "\ntheta = " + format_number(paths.a.start[Axis::kTheta]) +
         "\nz = " + format_number(paths.a.start[Axis::kZ]) + "\n";
  out += "[wafer]\nfriction_coefficient = " + format_number(paths.a.wafer.friction_coefficient) +
         "\nsafety_factor = " + format_number(paths.a.wafer.safety_factor) + "\n";
  for (const auto& [name, segments] : {std::pair{"axis.r_A", &paths.a.axes[Axis::kR]},
                                       {"axis.r_B", &paths.b.axes[Axis::kR]},
                                       {"axis.theta", &paths.a.axes[Axis::kTheta]},
                                       {"axis.z", &paths.a.axes[Axis::kZ]}}) {
    for (const PathSegmentSpec& s : *segments) out += segment_table(name, s);
  }
  return out;
}

}  // namespace takt
