#include "takt/spec/path_file.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/profile/signed_limits.hpp"
#include "takt/profile/synchronization.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt {
namespace {

constexpr std::string_view kPathKind = "path";

// One [[axis.X.segment]]: its target, its start time (the previous segment's end when absent), and
// a profile spec's keys over |target − from|.
PathSegmentSpec read_segment(TomlReader& table, double from, double previous_end,
                             const BoundaryRates& rates) {
  const double target = table.number("target");
  const double start_time = table.optional_number("start_time").value_or(previous_end);
  const double distance = std::abs(target - from);
  if (distance == 0.0 && !rates.moving())
    throw InputError(table.field("target") + " equals the axis' position before it (" + format_number(from) +
                     "): a segment must move");
  // The profile runs forwards over |Δ|: a moving start is given in its frame.
  const double direction =
      direction_of(State{from, rates.velocity, rates.acceleration, 0.0}, State{target, 0.0, 0.0, 0.0});
  try {
    SpecifiedProfile made = read_segment_profile(
        table, distance, BoundaryRates{direction * rates.velocity, direction * rates.acceleration});
    return {target, start_time, std::move(made.profile), made.limits};
  } catch (const InputError& e) {
    // The reader's messages name the dotted key; the profile builders' name the key in the table.
    const std::string what = e.what();
    const std::string field = table.field("");
    if (what.find(field) != std::string::npos) throw;
    throw InputError(field.substr(0, field.size() - 1) + ": " + what);
  }
}

// An axis' segments; the first starts in `rates` (the path's [start] rates, at rest by default).
std::vector<PathSegmentSpec> read_segments(TomlReader& axis, double from, const BoundaryRates& rates = {}) {
  std::vector<PathSegmentSpec> out;
  double end = 0.0;
  constexpr std::string_view kContext = "(a path axis holds [[segment]] tables)";
  if (!axis.has("segment")) axis.reject_unknown(kContext, {"segment"});  // a stray key is the likelier fault
  for (TomlReader segment : axis.tables("segment")) {
    out.push_back(read_segment(segment, from, end, out.empty() ? rates : BoundaryRates{}));
    from = out.back().target;
    end = out.back().start_time + out.back().profile.duration();
  }
  axis.reject_unknown(kContext, {"segment"});
  return out;
}

PathSpec read_path_root(TomlReader& root) {
  if (root.string("kind") != kPathKind) throw InputError("kind must be \"path\"");
  if (auto start = root.table("start"); start && (start->has("r_A") || start->has("r_B")))
    throw InputError(start->field("r_A") +
                     ": a dual-blade robot's path (r_A, r_B), which takt evaluate and takt sample read; "
                     "this command runs a single blade's (docs/cell-spec.md, \"takt swap\")");
  PathSpec spec;
  read_end_state(root, "start", spec.start, spec.start_rates);
  spec.wafer = read_slip_condition(root);
  if (auto axes = root.table("axis")) {
    for (const Axis a : kAllAxes) {
      const BoundaryRates rates{spec.start_rates.velocity[a], spec.start_rates.acceleration[a]};
      if (auto axis = axes->table(to_string(a))) spec.axes[a] = read_segments(*axis, spec.start[a], rates);
    }
    axes->reject_unknown("(an axis of a polar robot)", {"r", "theta", "z"});
  }
  root.reject_unknown("in a path file", {"kind", "start", "wafer", "axis"});
  return spec;
}

// [start] of a dual-blade path: each blade's r, the shared θ and z.
BladePaths read_blade_start(TomlReader& root) {
  auto start = root.table("start");
  if (!start) throw InputError("start is missing (a [start] table with r_A, r_B, theta, z is required)");
  BladePaths out;
  for (PathSpec* p : {&out.a, &out.b}) {
    p->start[Axis::kR] = start->number(p == &out.a ? "r_A" : "r_B");
    p->start[Axis::kTheta] = start->optional_number("theta").value_or(0.0);
    p->start[Axis::kZ] = start->optional_number("z").value_or(0.0);
  }
  start->reject_unknown("(a dual-blade robot's start)", {"r_A", "r_B", "theta", "z"});
  return out;
}

// [carried]: each blade's spans [from, until] [s], ordered and within the path.
BladeSpans read_carried(TomlReader& root, double duration) {
  BladeSpans out;
  auto carried = root.table("carried");
  if (!carried) {  // each blade carries a wafer throughout
    out = {{{{0.0, duration}}, {{0.0, duration}}}};
    return out;
  }
  for (std::size_t i = 0; i < kBlades; ++i) {
    const std::string_view name = kBladeNames[i];
    if (!carried->has(name)) continue;
    double last = 0.0;
    for (const std::vector<double>& span : carried->number_rows(name)) {
      if (span.size() != 2 || span[0] < last || span[1] < span[0] || span[1] > duration)
        throw InputError(carried->field(name) + ": each span is [from, until], in order, within the path's " +
                         format_number(duration) + " s");
      out[i].emplace_back(span[0], last = span[1]);
    }
  }
  carried->reject_unknown("(a blade's spans)", {"A", "B"});
  return out;
}

BladePathSpec read_blade_path_root(TomlReader& root) {
  if (root.string("kind") != kPathKind) throw InputError("kind must be \"path\"");
  BladePathSpec spec;
  BladePaths& p = spec.paths;
  p = read_blade_start(root);
  p.a.wafer = p.b.wafer = read_slip_condition(root);
  if (auto axes = root.table("axis")) {
    if (auto r = axes->table("r_A")) p.a.axes[Axis::kR] = read_segments(*r, p.a.start[Axis::kR]);
    if (auto r = axes->table("r_B")) p.b.axes[Axis::kR] = read_segments(*r, p.b.start[Axis::kR]);
    for (const Axis a : {Axis::kTheta, Axis::kZ}) {
      if (auto axis = axes->table(to_string(a)))
        p.a.axes[a] = p.b.axes[a] = read_segments(*axis, p.a.start[a]);
    }
    axes->reject_unknown("(an axis of a dual-blade robot)", {"r_A", "r_B", "theta", "z"});
  }
  // Each blade's path checked on its own; its r named as the file names it.
  double duration = 0.0;
  for (const auto& [path, axis] : {std::pair{&p.a, "axis.r_A."}, std::pair{&p.b, "axis.r_B."}}) {
    try {
      duration = std::max(duration, Path(*path).duration());
    } catch (const InputError& e) {
      std::string what = e.what();
      if (const auto at = what.find("axis.r."); at != std::string::npos) what.replace(at, 7, axis);
      throw InputError(what);
    }
  }
  spec.carried = read_carried(root, duration);
  root.reject_unknown("in a dual-blade path file", {"kind", "start", "wafer", "axis", "carried"});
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
  out += "kind = \"path\"\n" + format_end_table("start", spec.start, spec.start_rates);
  out += "[wafer]\nfriction_coefficient = " + format_number(spec.wafer.friction_coefficient) +
         "\nsafety_factor = " + format_number(spec.wafer.safety_factor) + "\n";
  for (const Axis a : kAllAxes) {
    for (const PathSegmentSpec& s : spec.axes[a]) out += segment_table(axis_field(a), s);
  }
  return out;
}

bool is_blade_path_text(std::string_view toml_text) {
  try {
    const toml::table table = toml::parse(toml_text);
    const toml::table* start = table["start"].as_table();
    return table["kind"].value<std::string>() == kPathKind && start &&
           (start->contains("r_A") || start->contains("r_B"));
  } catch (const toml::parse_error&) {
    return false;
  }
}

BladePathSpec parse_blade_path_spec(std::string_view toml_text, std::string_view source) {
  try {
    const toml::table table = parse_toml(toml_text, source);
    TomlReader root(table, "");
    return read_blade_path_root(root);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(std::string(source), 0) == 0) throw;
    throw InputError(std::string(source) + ": " + what);
  }
}

std::string format_blade_path_spec(const BladePaths& paths, const BladeSpans& carried,
                                   std::string_view comment) {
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
  // When each blade carries a wafer: a blade it does not name carries none.
  out += "[carried]\n";
  for (std::size_t i = 0; i < kBlades; ++i) {
    if (carried[i].empty()) continue;
    out += std::string(kBladeNames[i]) + " = [";
    for (std::size_t k = 0; k < carried[i].size(); ++k)
      out += (k ? ", [" : "[") + format_number(carried[i][k].first) + ", " +
             format_number(carried[i][k].second) + "]";
    out += "]\n";
  }
  return out;
}

}  // namespace takt
