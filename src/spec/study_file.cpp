#include "takt/spec/study_file.hpp"

#include <cmath>
#include <numbers>
#include <set>

#include "takt/cell/transfer_design.hpp"
#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/io/toml_text.hpp"
#include "takt/physics/slip.hpp"
#include "takt/profile/bezier_ramp.hpp"
#include "takt/spec/cell_file.hpp"
#include "takt/spec/robot_file.hpp"

namespace takt {
namespace {

// The paper's moves, which its published profiles belong to.
constexpr double kPaperLinearDistance = 680.0;
constexpr double kPaperRotation = std::numbers::pi / 2;
constexpr const char* kDefaultTitle = "takt study";
constexpr double kMaxTiltDeg = 10.0;  // beyond it a droop is a wrong unit, not a drooping blade
// Bounds that only keep the integer casts defined (the settings' own validation reports the range).
constexpr long long kMaxCount = 1000000;
constexpr long long kMaxThreadsRead = 1024;
constexpr long long kMaxIterationsRead = 1000;
constexpr long long kMaxSeed = 4294967295LL;

double positive(TomlReader& t, std::string_view key, std::string_view unit) {
  const double v = t.number(key);
  if (!(v > 0.0))
    throw InputError(t.field(key) + " must be > 0 " + std::string(unit) + " (got " + format_number(v) + ")");
  return v;
}

int odd_degree(long long degree, const std::string& field) {
  if (degree < BezierRamp::kMinDegree || degree > BezierRamp::kMaxDegree || degree % 2 == 0) {
    throw InputError(field + " must be an odd degree from " + std::to_string(BezierRamp::kMinDegree) +
                     " to " + std::to_string(BezierRamp::kMaxDegree) + " (got " + std::to_string(degree) +
                     ")");
  }
  return int(degree);
}

std::vector<int> degrees(TomlReader& t, std::string_view key) {
  std::vector<int> out;
  for (double d : t.numbers(key)) {
    if (d != std::floor(d))
      throw InputError(t.field(key) + " must hold whole numbers (got " + format_number(d) + ")");
    out.push_back(odd_degree((long long)d, t.field(key)));
  }
  return out;
}

StudyMove read_move(TomlReader& m) {
  StudyMove move;
  move.name = m.string("name");
  if (move.name.empty() ||
      move.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos) {
    throw InputError(m.field("name") +
                     " must be lower-case letters, digits, '_' or '-' (it names files; got \"" + move.name +
                     "\")");
  }
  move.radius = m.optional_number("radius");
  const std::string unit = move.radius ? "rad" : "mm";
  move.distance = positive(m, "distance", unit);
  move.velocity = positive(m, "velocity", unit + "/s");
  move.motor_time_constant = positive(m, "motor_time_constant", "s");
  if (move.radius && !(*move.radius > 0.0))
    throw InputError(m.field("radius") + " must be > 0 mm (got " + format_number(*move.radius) + ")");
  if (m.has("degrees")) {
    move.degrees = degrees(m, "degrees");
    if (move.degrees.empty()) throw InputError(m.field("degrees") + " must name at least one degree");
  }
  if (m.has("asymmetric")) {
    const std::vector<int> pair = degrees(m, "asymmetric");
    if (pair.size() != 2) throw InputError(m.field("asymmetric") + " must be [accel degree, decel degree]");
    move.asymmetric = {pair[0], pair[1]};
  }
  if (m.has("paper")) move.paper = m.choice("paper", kPaperMoves);
  // The paper's profiles were made for its own moves: compared with any other they mean nothing.
  if (move.paper == PaperMove::kLinear &&
      (move.rotary() || std::fabs(move.distance - kPaperLinearDistance) > 1e-9)) {
    throw InputError(m.field("paper") + " = \"linear\" needs the paper's move: distance = 680 mm, no radius");
  }
  if (move.paper == PaperMove::kRotation &&
      (!move.rotary() || std::fabs(move.distance - kPaperRotation) > 1e-9)) {
    throw InputError(
        m.field("paper") +
        " = \"rotation\" needs the paper's move: distance = 1.5707963267948966 rad with a radius");
  }
  m.reject_unknown("in a move", {"name", "distance", "velocity", "motor_time_constant", "radius", "degrees",
                                 "asymmetric", "paper"});
  return move;
}

// [wafer]: every key optional over the paper's wafer, checked against the tilt thresholds.
void read_wafer(TomlReader& w, StudySpec& spec) {
  Wafer& wafer = spec.wafer;
  wafer.friction_coefficient = w.optional_number("friction_coefficient").value_or(wafer.friction_coefficient);
  spec.safety_factor = w.optional_number("safety_factor").value_or(spec.safety_factor);
  wafer.mass = w.optional_number("mass").value_or(wafer.mass);
  wafer.tilt_accel_deg = w.optional_number("tilt_accel_deg").value_or(wafer.tilt_accel_deg);
  wafer.tilt_decel_deg = w.optional_number("tilt_decel_deg").value_or(wafer.tilt_decel_deg);
  wafer.drag = w.optional_number("drag").value_or(wafer.drag);
  w.reject_unknown(
      "", {"friction_coefficient", "safety_factor", "mass", "tilt_accel_deg", "tilt_decel_deg", "drag"});
  const auto require = [&](bool ok, const char* key, const std::string& rule, double value) {
    if (!ok) throw InputError(w.field(key) + " must be " + rule + " (got " + format_number(value) + ")");
  };
  require(wafer.friction_coefficient > 0.0, "friction_coefficient", "> 0", wafer.friction_coefficient);
  require(spec.safety_factor >= 1.0, "safety_factor", ">= 1", spec.safety_factor);
  require(wafer.mass > 0.0, "mass", "> 0 kg", wafer.mass);
  require(wafer.tilt_accel_deg >= 0.0 && wafer.tilt_accel_deg <= kMaxTiltDeg, "tilt_accel_deg",
          "in [0, 10] degrees", wafer.tilt_accel_deg);
  require(wafer.tilt_decel_deg >= 0.0 && wafer.tilt_decel_deg <= kMaxTiltDeg, "tilt_decel_deg",
          "in [0, 10] degrees", wafer.tilt_decel_deg);
  require(wafer.drag >= 0.0, "drag", ">= 0 N", wafer.drag);
  try {
    (void)tilt_slip_limits(wafer, spec.safety_factor);
  } catch (const InputError& e) {
    throw InputError(std::string("wafer: ") + e.what());
  }
}

void read_moves(TomlReader& root, StudySpec& spec) {
  if (!root.has("move")) throw InputError("move is missing (one [[move]] table per move)");
  std::set<std::string> names;
  for (TomlReader m : root.tables("move")) {
    spec.moves.push_back(read_move(m));
    if (!names.insert(spec.moves.back().name).second)
      throw InputError(m.field("name") + " \"" + spec.moves.back().name + "\" names two moves");
  }
  if (spec.moves.empty()) throw InputError("move must hold at least one move");
}

// Out-of-range integers are clamped only to keep the casts defined; validate() reports them.
void read_optimizer(TomlReader& o, OptimizerOptions& opt) {
  if (o.has("population")) opt.population = int(std::clamp(o.integer("population"), -1LL, kMaxCount));
  if (o.has("generations")) opt.generations = int(std::clamp(o.integer("generations"), -1LL, kMaxCount));
  if (o.has("seed")) {
    const long long seed = o.integer("seed");
    if (seed < 0 || seed > kMaxSeed) throw InputError("optimizer.seed must be from 0 to 4294967295");
    opt.seed = unsigned(seed);
  }
  if (o.has("threads")) opt.threads = int(std::clamp(o.integer("threads"), -1LL, kMaxThreadsRead));
  o.reject_unknown("", {"population", "generations", "seed", "threads"});
  opt.validate();  // its messages name optimizer.KEY
}

void read_comparators(TomlReader& c, StudySpec& spec) {
  spec.scurve_jerk_fraction = c.optional_number("scurve_jerk_fraction").value_or(spec.scurve_jerk_fraction);
  if (!(spec.scurve_jerk_fraction > 0.0 && spec.scurve_jerk_fraction <= 1.0)) {
    throw InputError("comparators.scurve_jerk_fraction must be in (0, 1] (got " +
                     format_number(spec.scurve_jerk_fraction) + ")");
  }
  if (c.has("shaper")) spec.shaper = c.choice("shaper", kTunedShaperKinds);
  c.reject_unknown("", {"scurve_jerk_fraction", "shaper"});
}

void read_ilc(TomlReader& i, IlcSettings& ilc) {
  if (i.has("iterations"))
    ilc.iterations = int(std::clamp(i.integer("iterations"), -1LL, kMaxIterationsRead));
  ilc.gain = i.optional_number("gain").value_or(ilc.gain);
  ilc.cutoff = i.optional_number("cutoff").value_or(ilc.cutoff);
  i.reject_unknown("", {"iterations", "gain", "cutoff"});
  try {
    ilc.validate();
  } catch (const InputError& e) {
    // Its messages name the command's options (--gain); here they are keys of [ilc].
    std::string what = e.what();
    if (what.rfind("--", 0) == 0) what.erase(0, 2);
    throw InputError("ilc." + what);
  }
}

// The robot inline ([robot]), from a file (robot_file, relative to `base`), or the built-in one;
// without a wafer either way (the study's is its [wafer]).
RobotModel read_study_robot(TomlReader& root, const std::filesystem::path& base) {
  if (root.has("robot") && root.has("robot_file"))
    throw InputError("give the robot either as [robot] or as robot_file, not both");
  if (auto r = root.table("robot")) {
    if (r->has("wafer")) throw InputError("robot.wafer: the study's wafer is its [wafer] table");
    try {
      return read_robot(*r);
    } catch (const InputError& e) {
      throw InputError(std::string("robot.") + e.what());
    }
  }
  if (root.has("robot_file")) {
    const std::filesystem::path file = base / root.path("robot_file");
    RobotModel robot = load_robot_spec(file);
    if (robot.wafer) throw InputError(file.string() + ": wafer: the study's wafer is its [wafer] table");
    return robot;
  }
  RobotModel robot = default_robot();
  robot.wafer.reset();
  return robot;
}

// A transfer search's settings from a table: population (a multiple of 4), generations and seed.
OptimizerOptions read_transfer_search(TomlReader& t, OptimizerOptions out) {
  out.population = t.integer_in("population", 8, 100000, out.population);
  out.generations = t.integer_in("generations", 1, 1000000, out.generations);
  out.seed = unsigned(t.integer_in("seed", 0, 4294967295LL, out.seed));
  if (out.population % 4 != 0)
    throw InputError(t.field("population") + " must be a multiple of 4 (got " +
                     std::to_string(out.population) + ")");
  return out;
}

// A table's cell: its `file`, relative to the study (kept in `file`), or the built-in one.
Cell table_cell(TomlReader& t, const std::filesystem::path& base, std::string& file, Cell (*built_in)()) {
  if (!t.has("file")) return built_in();
  file = t.path("file");
  return load_cell(base / file);
}

// A nested table's search: its defaults, with the cell's seed unless given and the cell's threads.
OptimizerOptions nested_search(TomlReader& t, OptimizerOptions defaults, const OptimizerOptions& cell) {
  defaults.seed = cell.seed;
  defaults.threads = cell.threads;
  return read_transfer_search(t, defaults);
}

// [cell.linkage]: the route on a frog-leg or SCARA arm (a file relative to the study, or the built-in
// frog-leg) and its search (the cell's seed unless given).
StudyLinkage read_study_linkage(TomlReader& l, const std::filesystem::path& base,
                                const OptimizerOptions& cell) {
  StudyLinkage out;
  out.cell = table_cell(l, base, out.file, default_linkage_cell);
  if (out.cell.kinematics.polar())
    throw InputError(l.field("file") +
                     ": must be a frog-leg or SCARA cell (its robot.kinematics.kind is polar)");
  OptimizerOptions search = default_transfer_optimizer();
  search.generations = kStudyLinkageGenerations;
  out.search = nested_search(l, search, cell);
  l.reject_unknown("", {"file", "population", "generations", "seed"});
  return out;
}

// [cell.cluster]: a cluster tool (a file relative to the study, or the built-in one), its route, its
// lot and its search (the cell's seed unless given).
StudyCluster read_study_cluster(TomlReader& k, const std::filesystem::path& base,
                                const OptimizerOptions& cell) {
  StudyCluster out;
  out.cell = table_cell(k, base, out.file, default_cluster_cell);
  out.route = k.has("route") ? k.strings("route")
                             : std::vector<std::string>(kStudyClusterRoute.begin(), kStudyClusterRoute.end());
  out.wafers = int(k.integer_in("wafers", 1, 100000, kStudyClusterWafers));
  OptimizerOptions search = default_transfer_optimizer();
  search.population = kStudyClusterPopulation;
  search.generations = kStudyClusterGenerations;
  out.search = nested_search(k, search, cell);
  k.reject_unknown("", {"file", "route", "wafers", "population", "generations", "seed"});
  return out;
}

// [cell]: the route, the cell (a file relative to the study, or the built-in one) and its search.
StudyCell read_study_cell(TomlReader& c, const std::filesystem::path& base, int threads) {
  StudyCell out;
  out.route = c.strings("route");
  out.cell = table_cell(c, base, out.file, default_cell);
  OptimizerOptions search = default_transfer_optimizer();
  search.threads = threads;
  out.search = read_transfer_search(c, search);
  if (auto l = c.table("linkage")) out.linkage = read_study_linkage(*l, base, out.search);
  if (auto k = c.table("cluster")) out.cluster = read_study_cluster(*k, base, out.search);
  c.reject_unknown("", {"route", "file", "population", "generations", "seed", "linkage", "cluster"});
  return out;
}

StudySpec build(TomlReader& root, const std::filesystem::path& base) {
  StudySpec spec;
  spec.title = root.has("title") ? root.string("title") : kDefaultTitle;
  if (auto w = root.table("wafer")) read_wafer(*w, spec);
  read_moves(root, spec);
  if (auto o = root.table("optimizer")) read_optimizer(*o, spec.optimizer);
  if (auto c = root.table("comparators")) read_comparators(*c, spec);
  if (auto i = root.table("ilc")) read_ilc(*i, spec.ilc);
  spec.robot = read_study_robot(root, base);
  if (auto c = root.table("cell")) spec.cell = read_study_cell(*c, base, spec.optimizer.threads);
  root.reject_unknown("in a study", {"title", "wafer", "move", "optimizer", "comparators", "ilc", "robot",
                                     "robot_file", "cell"});
  return spec;
}

std::string numbers(const std::vector<int>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + std::to_string(values[i]);
  return out + "]";
}

}  // namespace

StudySpec parse_study_spec(std::string_view toml_text, std::string_view source,
                           const std::filesystem::path& base) {
  return read_toml(toml_text, source, [&](TomlReader& root) { return build(root, base); });
}

StudySpec load_study_spec(const std::filesystem::path& path) {
  return parse_study_spec(read_text_file(path), path.string(), path.parent_path());
}

StudySpec default_study_spec() {
  return parse_study_spec(default_study_text(), "built-in study");
}

std::string format_study_spec(const StudySpec& spec) {
  std::string out = "# The effective configuration of a takt study: every setting, the robot inline.\n";
  out += "title = " + toml_string(spec.title) + "\n\n[wafer]\n";
  const Wafer& w = spec.wafer;
  out += "friction_coefficient = " + format_number(w.friction_coefficient) +
         "\nsafety_factor = " + format_number(spec.safety_factor) + "\nmass = " + format_number(w.mass) +
         "\ntilt_accel_deg = " + format_number(w.tilt_accel_deg) +
         "\ntilt_decel_deg = " + format_number(w.tilt_decel_deg) + "\ndrag = " + format_number(w.drag) + "\n";
  for (const StudyMove& m : spec.moves) {
    out += "\n[[move]]\nname = " + toml_string(m.name) + "\ndistance = " + format_number(m.distance) +
           "\nvelocity = " + format_number(m.velocity) +
           "\nmotor_time_constant = " + format_number(m.motor_time_constant) + "\n";
    if (m.radius) out += "radius = " + format_number(*m.radius) + "\n";
    out += "degrees = " + numbers(m.degrees) + "\n";
    if (m.asymmetric) out += "asymmetric = " + numbers({m.asymmetric->first, m.asymmetric->second}) + "\n";
    out += "paper = \"" + std::string(to_string(m.paper)) + "\"\n";
  }
  const OptimizerOptions& o = spec.optimizer;
  out += "\n[optimizer]\npopulation = " + std::to_string(o.population) +
         "\ngenerations = " + std::to_string(o.generations) + "\nseed = " + std::to_string(o.seed) +
         "\nthreads = " + std::to_string(o.threads) + "\n";
  out += "\n[comparators]\nscurve_jerk_fraction = " + format_number(spec.scurve_jerk_fraction) +
         "\nshaper = \"" + std::string(to_string(spec.shaper)) + "\"\n";
  out += "\n[ilc]\niterations = " + std::to_string(spec.ilc.iterations) +
         "\ngain = " + format_number(spec.ilc.gain) + "\ncutoff = " + format_number(spec.ilc.cutoff) + "\n\n";
  RobotModel robot = spec.robot;
  robot.wafer.reset();
  out += format_robot_spec(robot, "robot.");
  if (spec.cell) {
    std::string route;
    for (const std::string& s : spec.cell->route) route += (route.empty() ? "" : ", ") + toml_string(s);
    const OptimizerOptions& c = spec.cell->search;
    if (!spec.cell->file.empty())
      out += "\n[cell]\nfile = \"" + std::string(kStudyCellFile) + "\"";
    else
      out += "\n[cell]";
    out += "\nroute = [" + route + "]\npopulation = " + std::to_string(c.population) +
           "\ngenerations = " + std::to_string(c.generations) + "\nseed = " + std::to_string(c.seed) + "\n";
    if (const std::optional<StudyLinkage>& l = spec.cell->linkage) {
      out += "\n[cell.linkage]\n";
      if (!l->file.empty()) out += "file = \"" + std::string(kStudyLinkageFile) + "\"\n";
      out += "population = " + std::to_string(l->search.population) +
             "\ngenerations = " + std::to_string(l->search.generations) +
             "\nseed = " + std::to_string(l->search.seed) + "\n";
    }
    if (const std::optional<StudyCluster>& k = spec.cell->cluster) {
      out += "\n[cell.cluster]\n";
      if (!k->file.empty()) out += "file = \"" + std::string(kStudyClusterFile) + "\"\n";
      std::string route;
      for (const std::string& s : k->route) route += (route.empty() ? "" : ", ") + toml_string(s);
      out += "route = [" + route + "]\nwafers = " + std::to_string(k->wafers) +
             "\npopulation = " + std::to_string(k->search.population) +
             "\ngenerations = " + std::to_string(k->search.generations) +
             "\nseed = " + std::to_string(k->search.seed) + "\n";
    }
  }
  return out;
}

}  // namespace takt
