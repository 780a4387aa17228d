#include "takt/spec/design_file.hpp"

#include <toml++/toml.h>

#include <cctype>
#include <cmath>
#include <limits>

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/physics/slip.hpp"
#include "takt/spec/robot_file.hpp"

namespace takt {

namespace {

// What a design spec's integers may be.
constexpr long long kMinPopulation = 8;  // NSGA-II needs a few parents per front
constexpr long long kMaxPopulation = 100000;
constexpr long long kMaxGenerations = 1000000;
constexpr long long kMaxRobustPoints = 101;
constexpr int kDefaultDegree = 3;  // the paper's cubic, when a spec names no degree

}  // namespace

void read_optimizer_options(TomlReader& opt, OptimizerOptions& o) {
  o.population = opt.integer_in("population", kMinPopulation, kMaxPopulation, o.population);
  o.generations = opt.integer_in("generations", 1, kMaxGenerations, o.generations);
  o.seed = unsigned(opt.integer_in("seed", 0, std::numeric_limits<int>::max(), o.seed));
  o.threads = opt.integer_in("threads", 1, OptimizerOptions::kMaxThreads, o.threads);
}

namespace {

RampDesignBounds read_ramp(TomlReader ramp, DesignSpec::DecelMethod* method) {
  const int degree =
      ramp.integer_in("degree", BezierRamp::kMinDegree, BezierRamp::kMaxDegree, kDefaultDegree);
  if (degree % 2 == 0)
    throw InputError(ramp.field("degree") + " must be odd (got " + std::to_string(degree) + ")");
  RampDesignBounds b = default_ramp_bounds(degree);
  if (ramp.has("ratio_min")) b.ratio_min = ramp.numbers("ratio_min");
  if (ramp.has("ratio_max")) b.ratio_max = ramp.numbers("ratio_max");
  if (method && ramp.has("method")) *method = ramp.choice("method", kDecelMethods);
  if (method) {
    ramp.reject_unknown("in a design ramp", {"degree", "ratio_min", "ratio_max", "method"});
  } else {
    ramp.reject_unknown("in a design ramp", {"degree", "ratio_min", "ratio_max"});
  }
  return b;
}

SlipLimits read_slip(TomlReader slip, std::optional<double>& radius) {
  const double mu = slip.number("friction_coefficient");
  const double safety = slip.optional_number("safety_factor").value_or(kDefaultSafetyFactor);
  radius = slip.optional_number("radius");
  if (radius && !(*radius > 0.0)) {
    throw InputError("slip.radius must be a finite number > 0 mm (got " + format_number(*radius) + ")");
  }
  SlipLimits limits;
  if (slip.has("tilt_accel_deg") || slip.has("tilt_decel_deg") || slip.has("drag") ||
      slip.has("wafer_mass")) {
    Wafer w;
    w.friction_coefficient = mu;
    w.tilt_accel_deg = slip.optional_number("tilt_accel_deg").value_or(0.0);
    w.tilt_decel_deg = slip.optional_number("tilt_decel_deg").value_or(0.0);
    w.drag = slip.optional_number("drag").value_or(0.0);
    w.mass = slip.number("wafer_mass");
    limits = tilt_slip_limits(w, safety);
  } else {
    limits = friction_slip_limits(mu, safety);
  }
  slip.reject_unknown("", {"friction_coefficient", "safety_factor", "tilt_accel_deg", "tilt_decel_deg",
                           "drag", "wafer_mass", "radius"});
  return limits;
}

// The move and its limits: distance, [limits], and the slip limits from [limits] or [slip].
void read_move(TomlReader& root, DesignSpec& spec) {
  spec.limits.distance = root.number("distance");
  auto limits = root.table("limits");
  if (!limits) throw InputError("limits is missing (a [limits] table with velocity and motor_time_constant)");
  spec.limits.velocity = limits->number("velocity");
  spec.limits.motor_time_constant = limits->number("motor_time_constant");
  const auto accel_limit = limits->optional_number("acceleration");
  const auto decel_limit = limits->optional_number("deceleration");
  limits->reject_unknown("", {"velocity", "motor_time_constant", "acceleration", "deceleration"});
  if (auto slip = root.table("slip")) {
    if (accel_limit || decel_limit) {
      throw InputError(
          "give the slip limits either as limits.acceleration/deceleration or as [slip], not both");
    }
    const SlipLimits s = read_slip(*slip, spec.radius);
    // A rotary move's wafer at radius r sees r·α: the limits on α are the slip limits over r.
    const double r = spec.radius.value_or(1.0);
    spec.limits.acceleration = s.acceleration / r;
    spec.limits.deceleration = s.deceleration / r;
    spec.limits.rotary = spec.radius.has_value();
  } else {
    if (!accel_limit) throw InputError("limits.acceleration is missing (or give a [slip] table)");
    spec.limits.acceleration = *accel_limit;
    spec.limits.deceleration = decel_limit.value_or(*accel_limit);
  }
}

void read_optimizer(TomlReader& opt, DesignSpec& spec) {
  read_optimizer_options(opt, spec.optimizer);
  if (opt.has("jerk_model")) {
    spec.jerk_model = opt.choice("jerk_model", kJerkModels);
    if (spec.jerk_model == DesignSpec::JerkModel::kResponseSurface &&
        (spec.accel.degree != 5 || spec.decel)) {
      throw InputError(
          "optimizer.jerk_model = \"response-surface\" is the paper's quintic model: it needs "
          "accel.degree = 5 and no [decel]");
    }
  }
  if (opt.has("objective")) spec.objective = opt.choice("objective", kObjectives);
  if (opt.has("against")) spec.against = opt.choice("against", kAgainstChoices);
  if (opt.has("robot")) spec.robot_file = opt.path("robot");
  if (opt.has("shaper")) spec.shaper = opt.choice("shaper", kShaperFamilies);
  spec.impulses = opt.integer_in("impulses", 2, ShaperImpulses::kMaxCount, spec.impulses);
  opt.reject_unknown("", {"population", "generations", "seed", "threads", "jerk_model", "objective",
                          "against", "robot", "shaper", "impulses"});
}

RobustRange read_robust(TomlReader& robust) {
  RobustRange r;
  if (robust.has("frequency_range")) {
    const auto f = robust.numbers("frequency_range");
    if (f.size() != 2 || !(f[0] > 0.0 && f[0] <= f[1]))
      throw InputError("robust.frequency_range must be [lo, hi] multiples with 0 < lo <= hi");
    r.frequency_lo = f[0];
    r.frequency_hi = f[1];
  }
  if (robust.has("damping_range")) {
    const auto d = robust.numbers("damping_range");
    if (d.size() != 2 || !(d[0] >= 0.0 && d[0] <= d[1] && d[1] < 1.0))
      throw InputError("robust.damping_range must be [lo, hi] with 0 <= lo <= hi < 1");
    r.damping = std::pair{d[0], d[1]};
  }
  if (robust.has("mode")) r.mode = robust.choice("mode", kRobustModes);
  if (robust.has("points")) r.points = robust.integer_in("points", 2, kMaxRobustPoints, r.points);
  r.damping_points = robust.integer_in("damping_points", 2, kMaxRobustPoints, r.damping_points);
  robust.reject_unknown("", {"frequency_range", "damping_range", "mode", "points", "damping_points"});
  return r;
}

// The keys that only make sense together.
void check_combinations(TomlReader& root, const DesignSpec& spec) {
  if (spec.objective == DesignSpec::Objective::kJerk && (spec.robust || spec.robot_file)) {
    throw InputError("robust and robot need optimizer.objective = \"move-and-settle\"");
  }
  if (spec.objective == DesignSpec::Objective::kMoveAndSettle) {
    if (spec.decel && spec.decel_method == DesignSpec::DecelMethod::kPaper)
      throw InputError(
          "optimizer.objective = \"move-and-settle\" designs both ramps jointly (decel.method = \"joint\")");
    if (spec.jerk_model == DesignSpec::JerkModel::kResponseSurface)
      throw InputError("optimizer.objective = \"move-and-settle\" needs optimizer.jerk_model = \"exact\"");
    if (spec.against == SettlingObjective::Against::kRobustness && !spec.robust)
      throw InputError("optimizer.against = \"robustness\" needs a [robust] table");
  }
  if (spec.profile != DesignSpec::ProfileKind::kBezier) {
    const std::string kind(name_of(kDesignProfileKinds, spec.profile));
    if (spec.objective != DesignSpec::Objective::kMoveAndSettle)
      throw InputError("profile = \"" + kind + "\" needs optimizer.objective = \"move-and-settle\"");
    if (root.has("accel") || root.has("decel"))
      throw InputError("profile = \"" + kind +
                       "\" takes no [accel] or [decel]: its limits are the variables");
  }
  if (spec.shaper != ShaperFamily::kNone && spec.objective != DesignSpec::Objective::kMoveAndSettle)
    throw InputError("optimizer.shaper needs optimizer.objective = \"move-and-settle\"");
  if (spec.profile == DesignSpec::ProfileKind::kTrapezoid &&
      spec.against == SettlingObjective::Against::kJerk && root.has("optimizer") &&
      root.table("optimizer")->has("against"))
    throw InputError(
        "optimizer.against = \"jerk\" needs a finite jerk: a trapezoid design is single-objective, or with "
        "[robust] against robustness");
}

DesignSpec build(TomlReader& root) {
  DesignSpec spec;
  read_move(root, spec);
  auto accel = root.table("accel");
  spec.accel = accel ? read_ramp(*accel, nullptr) : default_ramp_bounds(kDefaultDegree);
  if (auto decel = root.table("decel")) spec.decel = read_ramp(*decel, &spec.decel_method);
  if (auto opt = root.table("optimizer")) read_optimizer(*opt, spec);
  if (root.has("profile")) spec.profile = root.choice("profile", kDesignProfileKinds);
  if (root.has("robot")) {
    if (spec.robot_file)
      throw InputError("give the robot file either as robot or as optimizer.robot, not both");
    spec.robot_file = root.path("robot");
  }
  if (auto robust = root.table("robust")) spec.robust = read_robust(*robust);
  check_combinations(root, spec);
  // A trapezoid has no finite jerk to trade against: with a range, its second objective is robustness.
  if (spec.profile == DesignSpec::ProfileKind::kTrapezoid && spec.robust)
    spec.against = SettlingObjective::Against::kRobustness;
  root.reject_unknown("in a design spec", {"distance", "limits", "slip", "accel", "decel", "optimizer",
                                           "robot", "robust", "profile"});
  spec.optimizer.validate();
  // Constructing the problem checks the limits and bounds.
  (void)BezierDesignProblem(spec.limits, spec.accel, spec.decel);
  return spec;
}

}  // namespace

DesignSpec parse_design_spec(std::string_view toml_text, std::string_view source) {
  return read_toml(toml_text, source, [](TomlReader& root) { return build(root); });
}

namespace {

// A folder name: letters, digits, '.', '_' and '-', not starting with '.'.
bool safe_name(const std::string& name) {
  if (name.empty() || name.front() == '.' || name.size() > 100) return false;
  for (const char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) return false;
  }
  return true;
}

// defaults, then the move's keys over them; sub-tables merge key by key.
toml::table merged(const toml::table& defaults, const toml::table& move) {
  toml::table out = defaults;
  for (const auto& [key, node] : move) {
    auto* base = out.get(key);
    if (base && base->is_table() && node.is_table()) {
      for (const auto& [k, v] : *node.as_table()) base->as_table()->insert_or_assign(k, v);
    } else {
      out.insert_or_assign(key, node);
    }
  }
  return out;
}

}  // namespace

DesignInput parse_design_input(std::string_view toml_text, std::string_view source) {
  const toml::table table = parse_toml(toml_text, source);
  const std::string where(source);
  const toml::node* moves = table.get("move");
  if (!moves) {
    try {
      TomlReader root(table, "");
      return {false, {{"", build(root)}}};
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  const auto* array = moves->as_array();
  if (!array || array->empty())
    throw InputError(where + ": move must be a non-empty array of tables ([[move]])");
  toml::table defaults = table;
  defaults.erase("move");
  DesignInput input{true, {}};
  for (std::size_t i = 0; i < array->size(); ++i) {
    const auto* move = (*array)[i].as_table();
    const std::string at = where + ": move[" + std::to_string(i) + "]";
    if (!move) throw InputError(at + " must be a table");
    const auto* name = move->get_as<std::string>("name");
    if (!name) throw InputError(at + ".name is missing (a folder name for the move's outputs)");
    const std::string n = name->get();
    if (!safe_name(n)) {
      throw InputError(at + ".name must be letters, digits, '.', '_' or '-' (got \"" + n + "\")");
    }
    for (const auto& other : input.moves) {
      if (other.name == n) throw InputError(at + ".name \"" + n + "\" is used twice");
    }
    toml::table spec_table = merged(defaults, *move);
    spec_table.erase("name");
    try {
      TomlReader root(spec_table, "");
      input.moves.push_back({n, build(root)});
    } catch (const InputError& e) {
      throw InputError(where + ": move \"" + n + "\": " + e.what());
    }
  }
  return input;
}

namespace {

// A robot file named in a spec is read relative to the spec's folder.
void resolve_robot(DesignSpec& spec, const std::filesystem::path& path) {
  if (spec.robot_file && std::filesystem::path(*spec.robot_file).is_relative())
    spec.robot_file = (path.parent_path() / *spec.robot_file).string();
}

}  // namespace

DesignInput load_design_input(const std::filesystem::path& path) {
  DesignInput input = parse_design_input(read_text_file(path), path.string());
  for (auto& move : input.moves) resolve_robot(move.spec, path);
  return input;
}

DesignSpec load_design_spec(const std::filesystem::path& path) {
  DesignSpec spec = parse_design_spec(read_text_file(path), path.string());
  resolve_robot(spec, path);
  return spec;
}

RobotModel design_robot(const DesignSpec& spec, const std::string& source) {
  if (!spec.robot_file) return default_robot();
  try {
    return load_robot_spec(*spec.robot_file);
  } catch (const InputError& e) {
    throw InputError(source + ": robot: " + e.what());
  }
}

}  // namespace takt
