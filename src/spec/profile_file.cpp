#include "takt/spec/profile_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/profile/boundary_profile.hpp"
#include "takt/profile/scurve.hpp"
#include "takt/profile/synchronization.hpp"

namespace takt {
namespace {

std::string context(std::string_view kind) {
  return "for kind \"" + std::string(kind) + "\"";
}

RampShape read_bezier_ramp(TomlReader ramp, std::string_view kind) {
  // Out-of-range degrees are reported by BezierRamp; clamping only keeps the cast defined.
  const int degree = int(std::clamp(ramp.integer("degree"), -1000LL, 1000LL));
  RampShape shape{degree, ramp.number("time"), ramp.numbers("ratios")};
  ramp.reject_unknown(context(kind), {"degree", "time", "ratios"});
  return shape;
}

SCurveRamp read_scurve_ramp(TomlReader ramp, std::string_view kind) {
  SCurveRamp r;
  r.time = ramp.number("time");
  if (auto fraction = ramp.optional_number("jerk_fraction")) r.jerk_fraction = *fraction;
  ramp.reject_unknown(context(kind), {"time", "jerk_fraction"});
  return r;
}

}  // namespace

MotionLimits read_limits(TomlReader& root, std::string_view kind, bool with_jerk) {
  auto limits = root.table("limits");
  if (!limits)
    throw InputError(root.field("limits") + " is missing (a [limits] table is required " + context(kind) +
                     ")");
  MotionLimits l;
  l.velocity = limits->number("velocity");
  l.acceleration = limits->number("acceleration");
  l.deceleration = limits->optional_number("deceleration").value_or(l.acceleration);
  if (with_jerk) {
    l.jerk = limits->number("jerk");
    l.decel_jerk = limits->optional_number("decel_jerk").value_or(l.jerk);
  }
  if (with_jerk) {
    limits->reject_unknown(context(kind), {"velocity", "acceleration", "deceleration", "jerk", "decel_jerk"});
  } else {
    limits->reject_unknown(context(kind), {"velocity", "acceleration", "deceleration"});
  }
  return l;
}

namespace {

// Where a table places its move: a profile file gives `distance`; an axis of a move file has
// `offset` instead and its distance from start and target.
struct Placement {
  std::vector<std::string_view> keys;  ///< the table's keys that place the move, read by its caller
  std::optional<double> distance;
  bool boundary_states = false;  ///< may a time-optimal profile have `[start]` / `[target]`?
  BoundaryRates given_start;     ///< the start's rates when the caller gives them (a path's first segment)
  /// The keys a table may hold: `kind`, the placement's, then the kind's own.
  [[nodiscard]] std::vector<std::string_view> allowed(std::initializer_list<std::string_view> own) const {
    std::vector<std::string_view> out{"kind"};
    out.insert(out.end(), keys.begin(), keys.end());
    out.insert(out.end(), own.begin(), own.end());
    out.push_back("duration_multiple");
    return out;
  }
  /// The same for a table of `kind`, with `[start]` / `[target]` where a time-optimal one may have them.
  [[nodiscard]] std::vector<std::string_view> allowed(ProfileKind kind,
                                                      std::initializer_list<std::string_view> own) const {
    std::vector<std::string_view> out = allowed(own);
    if (boundary_states && kind == ProfileKind::kTimeOptimal) out.insert(out.end(), {"start", "target"});
    return out;
  }
};

TomlReader required_table(TomlReader& root, std::string_view key, std::string_view kind) {
  auto table = root.table(key);
  if (!table)
    throw InputError(std::string(key) + " is missing (an [" + std::string(key) + "] table is required " +
                     context(kind) + ")");
  return *table;
}

// The accel ramp and the optional decel ramp of a bezier or scurve spec.
template <class Ramp, class Read>
std::pair<Ramp, std::optional<Ramp>> read_ramps(TomlReader& root, std::string_view kind,
                                                const Placement& place, Read read) {
  Ramp accel = read(required_table(root, "accel", kind), kind);
  std::optional<Ramp> decel;
  if (auto d = root.table("decel")) decel = read(*d, kind);
  root.reject_unknown(context(kind), place.allowed({"velocity", "accel", "decel", "shaper"}));
  return {std::move(accel), std::move(decel)};
}

std::optional<InputShaper> read_shaper(TomlReader& root) {
  auto t = root.table("shaper");
  if (!t) return std::nullopt;
  if (t->choice("kind", kShaperKinds) == InputShaper::Kind::kImpulses) {
    InputShaper general = impulse_shaper(t->numbers("times"), t->numbers("amplitudes"));
    t->reject_unknown("", {"kind", "times", "amplitudes"});
    return general;
  }
  InputShaper shaper;
  shaper.kind = t->choice("kind", kShaperKinds);
  shaper.frequency = t->number("frequency");
  shaper.damping = t->optional_number("damping").value_or(0.0);
  shaper.tolerance = t->optional_number("tolerance").value_or(shaper.tolerance);
  t->reject_unknown("", {"kind", "frequency", "damping", "tolerance"});
  (void)shaper_impulses(shaper);  // validates
  return shaper;
}

SpecifiedProfile build_base(TomlReader& root, const Placement& place);

// A profile file's `[start]` or `[target]`: the velocity and acceleration there (0 when absent).
BoundaryRates read_boundary(TomlReader& root, std::string_view key) {
  BoundaryRates rates;
  auto table = root.table(key);
  if (!table) return rates;
  rates.velocity = table->optional_number("velocity").value_or(0.0);
  rates.acceleration = table->optional_number("acceleration").value_or(0.0);
  table->reject_unknown("", {"velocity", "acceleration"});
  return rates;
}

// The boundary states of a table: its `[start]` and `[target]` where it may have them, else the
// start its caller gives (at rest but for a path's first segment).
std::pair<BoundaryRates, BoundaryRates> boundary_states(TomlReader& root, const Placement& place) {
  if (!place.boundary_states) return {place.given_start, {}};
  if (!(root.has("start") || root.has("target"))) return {};
  const ProfileKind kind = root.choice("kind", kProfileKinds);
  if (kind != ProfileKind::kTimeOptimal)
    throw InputError(root.field(root.has("start") ? "start" : "target") +
                     " is for kind \"time-optimal\" only (a \"" + std::string(to_string(kind)) +
                     "\" profile starts and ends at rest)");
  return {read_boundary(root, "start"), read_boundary(root, "target")};
}

// A time-optimal profile that starts or ends moving (docs/profile-spec.md, "Boundary states"), or
// none: states at rest leave the profile as it is without them.
std::optional<SpecifiedProfile> build_moving(TomlReader& root, const Placement& place,
                                             std::optional<double> multiple, bool shaped) {
  const auto [start, target] = boundary_states(root, place);
  if (!start.moving() && !target.moving()) return std::nullopt;
  const ProfileKind kind = root.choice("kind", kProfileKinds);
  if (kind != ProfileKind::kTimeOptimal)
    throw InputError(root.field("kind") + " must be \"time-optimal\" where the motion starts moving (got \"" +
                     std::string(to_string(kind)) + "\")");
  if (shaped)
    throw InputError(
        root.field("shaper") +
        " is not allowed with moving boundary states (a shaped profile starts and ends at rest)");
  const double distance = place.distance ? *place.distance : root.number("distance");
  const MotionLimits limits = read_limits(root, to_string(kind), true);
  root.reject_unknown(context(to_string(kind)), place.allowed(kind, {"limits"}));
  return SpecifiedProfile{Profile(kind, boundary_profile(distance, start, target, limits, multiple)), limits};
}

}  // namespace

std::optional<double> read_duration_multiple(TomlReader& table) {
  const std::optional<double> multiple = table.optional_number("duration_multiple");
  if (multiple && !(*multiple > 0.0))
    throw InputError(table.field("duration_multiple") + " must be > 0 [s] (got " + format_number(*multiple) +
                     ")");
  return multiple;
}

namespace {

SpecifiedProfile build(TomlReader& root, const Placement& place) {
  const std::optional<InputShaper> shaper = read_shaper(root);
  const std::optional<double> multiple = read_duration_multiple(root);
  if (auto moving = build_moving(root, place, multiple, shaper.has_value())) return *std::move(moving);
  SpecifiedProfile made = build_base(root, place);
  if (shaper)
    made.profile = Profile(ShapedProfile(std::make_shared<const Profile>(std::move(made.profile)), *shaper));
  if (multiple) made.profile = with_duration_multiple(made.profile, made.limits, *multiple);
  return made;
}

Profile build_bezier(TomlReader& root, double distance, const Placement& place) {
  const std::string_view kind = to_string(ProfileKind::kBezier);
  const double velocity = root.number("velocity");
  const auto [accel, decel] = read_ramps<RampShape>(root, kind, place, read_bezier_ramp);
  return Profile(BezierProfile(distance, velocity, accel, decel));
}

Profile build_scurve(TomlReader& root, double distance, const Placement& place) {
  const std::string_view kind = to_string(ProfileKind::kSCurve);
  const double velocity = root.number("velocity");
  const auto [accel, decel] = read_ramps<SCurveRamp>(root, kind, place, read_scurve_ramp);
  return {ProfileKind::kSCurve, scurve_profile(distance, velocity, accel, decel)};
}

// The kinds made from limits alone: time-optimal (with jerk limits) and trapezoid.
SpecifiedProfile build_limited(TomlReader& root, ProfileKind kind, double distance, const Placement& place) {
  const MotionLimits limits = read_limits(root, to_string(kind), kind == ProfileKind::kTimeOptimal);
  root.reject_unknown(context(to_string(kind)), place.allowed(kind, {"limits", "shaper"}));
  return {limit_driven_profile(kind, distance, limits), limits};
}

SpecifiedProfile build_base(TomlReader& root, const Placement& place) {
  const ProfileKind kind = root.choice("kind", kProfileKinds);
  const double distance = place.distance ? *place.distance : root.number("distance");
  switch (kind) {
    case ProfileKind::kBezier:
      return {build_bezier(root, distance, place), std::nullopt};
    case ProfileKind::kSCurve:
      return {build_scurve(root, distance, place), std::nullopt};
    case ProfileKind::kTimeOptimal:
    case ProfileKind::kTrapezoid:
      return build_limited(root, kind, distance, place);
  }
  return {build_bezier(root, distance, place), std::nullopt};  // unreachable: every kind is handled above
}

}  // namespace

SpecifiedProfile parse_specified_profile(std::string_view toml_text, std::string_view source) {
  return read_toml(toml_text, source, [](TomlReader& root) {
    return build(root, {{"distance"}, std::nullopt, true});
  });
}

Profile parse_profile_spec(std::string_view toml_text, std::string_view source) {
  return parse_specified_profile(toml_text, source).profile;
}

SpecifiedProfile read_axis_profile(TomlReader& table, double distance) {
  return build(table, {{"offset"}, distance});
}

SpecifiedProfile read_segment_profile(TomlReader& table, double distance, const BoundaryRates& start) {
  return build(table, {{"target", "start_time"}, distance, false, start});
}

namespace {

std::string comment_line(std::string_view comment) {
  if (comment.empty()) return {};
  std::string out = "# ";
  out += comment;
  return out + '\n';
}

}  // namespace

std::string format_limits_table(std::string_view table, const MotionLimits& l, bool with_jerk) {
  std::string out = "[";
  out += table;
  out += "]\nvelocity = " + format_number(l.velocity) + "\nacceleration = " + format_number(l.acceleration) +
         "\ndeceleration = " + format_number(l.deceleration) + "\n";
  if (with_jerk)
    out += "jerk = " + format_number(l.jerk) + "\ndecel_jerk = " + format_number(l.decel_jerk) + "\n";
  return out;
}

std::string format_time_optimal_spec(double distance, const MotionLimits& l, std::string_view comment) {
  return comment_line(comment) + "kind = \"time-optimal\"\ndistance = " + format_number(distance) + "\n" +
         format_limits_table("limits", l, true);
}

std::string format_profile_spec(const BezierProfile& profile, std::string_view comment) {
  std::string out = comment_line(comment);
  out += "kind = \"bezier\"\ndistance = " + format_number(profile.distance()) +
         "\nvelocity = " + format_number(profile.velocity()) + "\n";
  auto ramp = [&out](const char* table, const BezierRamp& r) {
    out += "[";
    out += table;
    out +=
        "]\ndegree = " + std::to_string(r.degree()) + "\ntime = " + format_number(r.time()) + "\nratios = [";
    const auto ratios = r.ratios();
    for (size_t i = 0; i < ratios.size(); ++i) {
      if (i > 0) out += ", ";
      out += format_number(ratios[i]);
    }
    out += "]\n";
  };
  ramp("accel", profile.accel());
  if (!profile.symmetric()) ramp("decel", profile.decel());
  return out;
}

std::string format_shaper_table(const InputShaper& shaper) {
  std::string out = "[shaper]\nkind = \"" + std::string(to_string(shaper.kind)) + "\"\n";
  if (shaper.kind == InputShaper::Kind::kImpulses) {
    auto list = [&](const char* key, const auto& values) {
      out += key;
      out += " = [";
      for (int i = 0; i < shaper.impulses.count; ++i) {
        if (i > 0) out += ", ";
        out += format_number(values[size_t(i)]);
      }
      out += "]\n";
    };
    list("times", shaper.impulses.time);
    list("amplitudes", shaper.impulses.amplitude);
    return out;
  }
  out += "frequency = " + format_number(shaper.frequency) + "\ndamping = " + format_number(shaper.damping) +
         "\n";
  if (shaper.kind == InputShaper::Kind::kEi) out += "tolerance = " + format_number(shaper.tolerance) + "\n";
  return out;
}

std::string format_designed_spec(const Profile& profile, const std::optional<MotionLimits>& limits,
                                 std::string_view comment) {
  if (const ShapedProfile* s = profile.shaped())
    return format_designed_spec(s->base(), limits, comment) + format_shaper_table(s->shaper());
  if (const BezierProfile* b = profile.bezier()) return format_profile_spec(*b, comment);
  if (!limits) throw std::logic_error("format_designed_spec needs the limits of a limit-driven profile");
  if (profile.kind() == ProfileKind::kTimeOptimal)
    return format_time_optimal_spec(profile.distance(), *limits, comment);
  if (profile.kind() == ProfileKind::kTrapezoid) {
    return comment_line(comment) + "kind = \"trapezoid\"\ndistance = " + format_number(profile.distance()) +
           "\n" + format_limits_table("limits", *limits, false);
  }
  throw std::logic_error("format_designed_spec writes Bezier, time-optimal and trapezoid profiles only");
}

Profile load_profile_spec(const std::filesystem::path& path) {
  return parse_profile_spec(read_text_file(path), path.string());
}

Profile rest_to_rest(Profile profile, std::string_view source, std::string_view use) {
  if (profile.rest_to_rest()) return profile;
  throw InputError(std::string(source) + ": start: " + std::string(use) +
                   " takes profiles from rest to rest (this one has moving boundary states: "
                   "docs/profile-spec.md)");
}

}  // namespace takt
