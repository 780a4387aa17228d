// takt.Move and takt.move: coordinated R-θ-Z moves from a move file or a dict of the same tables
// (docs/move-spec.md), with the numbers of `takt evaluate` and `takt sample`.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <toml++/toml.h>

#include <optional>
#include <string>
#include <vector>

#include "python_json.hpp"
#include "takt/coordinated/path_stop.hpp"
#include "takt/coordinated/replan.hpp"
#include "takt/design/move_design.hpp"
#include "takt/error.hpp"
#include "takt/export/move_csv.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/report/result_json.hpp"
#include "takt/report/stop_json.hpp"
#include "takt/spec/cell_file.hpp"
#include "takt/spec/move_design_file.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/path_file.hpp"
#include "takt/spec/stop_motion.hpp"

namespace py = pybind11;

namespace takt::python {
namespace {

constexpr std::string_view kMoveDictSource = "move";

toml::array to_toml_array(const py::handle& items, const std::string& field);

}  // namespace

// A dict of a file's tables as the TOML table the file would hold.
toml::table to_toml(const py::dict& d, const std::string& prefix) {
  toml::table t;
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    const std::string field = prefix + key;
    if (py::isinstance<py::dict>(v)) {
      t.insert(key, to_toml(py::reinterpret_borrow<py::dict>(v), field + "."));
    } else if (py::isinstance<py::bool_>(v)) {
      t.insert(key, v.cast<bool>());
    } else if (py::isinstance<py::int_>(v)) {
      t.insert(key, v.cast<long long>());
    } else if (py::isinstance<py::float_>(v)) {
      t.insert(key, v.cast<double>());
    } else if (py::isinstance<py::str>(v)) {
      t.insert(key, v.cast<std::string>());
    } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
      t.insert(key, to_toml_array(v, field));
    } else {
      throw InputError(field + " must be a number, string, list or dict (got " +
                       std::string(py::str(py::type::of(v).attr("__name__"))) + ")");
    }
  }
  return t;
}

namespace {

// A list of numbers, of lists of numbers ((r, f) pairs), or of dicts (an array of tables).
toml::array to_toml_array(const py::handle& items, const std::string& field) {
  toml::array a;
  std::size_t i = 0;
  for (const py::handle item : py::iterable(py::reinterpret_borrow<py::object>(items))) {
    const std::string at = field + "[" + std::to_string(i++) + "]";
    if (py::isinstance<py::dict>(item)) {
      a.push_back(to_toml(py::reinterpret_borrow<py::dict>(item), at + "."));
    } else if (py::isinstance<py::list>(item) || py::isinstance<py::tuple>(item)) {
      a.push_back(to_toml_array(item, at));
    } else if (py::isinstance<py::float_>(item) || py::isinstance<py::int_>(item)) {
      a.push_back(item.cast<double>());
    } else {
      throw InputError(field + " must hold numbers, lists or dicts");
    }
  }
  return a;
}

Move move_of(const py::object& spec) {
  if (py::isinstance<py::dict>(spec)) {
    const toml::table table = to_toml(py::reinterpret_borrow<py::dict>(spec), "");
    return make_move(read_move_spec(table, kMoveDictSource), kMoveDictSource);
  }
  return load_move(spec.cast<std::string>());
}

template <class Motion>
py::dict state_of(const Motion& move, double t) {
  const auto row = move_row(move, t);
  py::dict out;
  std::string_view header = kMoveCsvHeader;
  for (std::size_t i = 0; i < kMoveCsvColumns; ++i) {
    const std::size_t comma = header.find(',');
    if (i > 0) out[py::str(std::string(header.substr(0, comma)))] = row[i];
    header.remove_prefix(comma == std::string_view::npos ? header.size() : comma + 1);
  }
  return out;
}

}  // namespace

template <class Motion>
py::array_t<double> rows_of(const Motion& move, double rate) {
  std::vector<std::array<double, kMoveCsvColumns>> rows;
  {
    py::gil_scoped_release release;
    for_each_move_row(move, rate, "rate",
                      [&](const std::array<double, kMoveCsvColumns>& r) { rows.push_back(r); });
  }
  py::array_t<double> out({py::ssize_t(rows.size()), py::ssize_t(kMoveCsvColumns)});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (std::size_t c = 0; c < kMoveCsvColumns; ++c) a(py::ssize_t(k), py::ssize_t(c)) = rows[k][c];
  }
  return out;
}

template py::array_t<double> rows_of(const Move& move, double rate);
template py::array_t<double> rows_of(const Path& path, double rate);

namespace {

py::dict point_of(const PolarPoint& p) {
  py::dict out;
  for (const Axis a : kAllAxes) out[py::str(std::string(to_string(a)))] = p[a];
  return out;
}

}  // namespace

py::object move_design_of(const std::string& path) {
  const MoveDesignSpec spec = load_move_design_spec(path);
  std::optional<MoveDesign> d;
  {
    py::gil_scoped_release release;
    d.emplace(design_move(spec));
  }
  py::dict out = to_python(move_design_summary_json(*d, spec.optimizer));
  out["best"] = py::cast(Move(d->best));
  out["best_spec"] = format_move_spec(d->best);
  return out;
}

// The stop requested at `at`: summary.json's keys and `trajectory`, its rows.
py::dict stop_at(const Path& path, double at, const StopLimits& limits, double rate) {
  std::optional<PathStop> stop;
  std::vector<std::array<double, kMoveCsvColumns>> rows;
  {
    py::gil_scoped_release release;
    stop.emplace(fastest_stop(path, at, limits, rate));
    for_each_stop_row(*stop, rate, "rate",
                      [&](const std::array<double, kMoveCsvColumns>& r) { rows.push_back(r); });
  }
  py::dict out = to_python(stop_summary_json(stop_report(path, *stop, limits, rate)));
  py::array_t<double> trajectory({py::ssize_t(rows.size()), py::ssize_t(kMoveCsvColumns)});
  auto a = trajectory.mutable_unchecked<2>();
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (std::size_t c = 0; c < kMoveCsvColumns; ++c) a(py::ssize_t(k), py::ssize_t(c)) = rows[k][c];
  out["trajectory"] = trajectory;
  return out;
}

// One axis' limits from a dict: velocity, acceleration and jerk; deceleration and decel_jerk
// default to them.
MotionLimits motion_limits_of(const py::dict& d, const std::string& field) {
  std::optional<double> v, a, dec, j, dj;
  for (const auto& [k, value] : d) {
    const std::string key = py::str(k);
    const double x = value.cast<double>();
    if (key == "velocity")
      v = x;
    else if (key == "acceleration")
      a = x;
    else if (key == "deceleration")
      dec = x;
    else if (key == "jerk")
      j = x;
    else if (key == "decel_jerk")
      dj = x;
    else
      throw InputError(field + "." + key +
                       " is not a limit (velocity, acceleration, deceleration, jerk, decel_jerk)");
  }
  if (!v || !a || !j) throw InputError(field + " needs velocity, acceleration and jerk");
  MotionLimits l{*v, *a, dec.value_or(*a), *j, dj.value_or(*j)};
  validate(l, true);
  return l;
}

// Each axis' limits: `own` with the axes a dict {"r": {...}, "theta": {...}, "z": {...}} gives
// replaced, or a cell file's drive limits.
DriveLimits drive_limits_of(const py::object& limits, const std::optional<std::string>& cell_file,
                            const DriveLimits& own) {
  DriveLimits out = own;
  if (cell_file) {
    const Cell cell = load_cell(*cell_file);
    if (cell.linkage())
      throw InputError(
          "cell: the motors of a frog-leg or SCARA arm are not modelled here; give a polar cell");
    for (const Axis a : kAllAxes) out[a] = cell.limits[a];
  }
  if (limits.is_none()) return out;
  for (const auto& [k, v] : limits.cast<py::dict>()) {
    const std::string key = py::str(k);
    const auto axis = value_of(kAxes, key);
    if (!axis) throw InputError("limits." + key + " is not an axis (r, theta, z)");
    out[*axis] = motion_limits_of(v.cast<py::dict>(), "limits." + key);
  }
  return out;
}

// A point from a dict {r, theta, z}; a missing coordinate is `fallback`'s.
PolarPoint point_from(const py::dict& d, const PolarPoint& fallback) {
  PolarPoint p = fallback;
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    const auto axis = value_of(kAxes, key);
    if (!axis) throw InputError("target." + key + " is not an axis (r, theta, z)");
    p[*axis] = v.cast<double>();
  }
  return p;
}

py::dict limits_dict(const DriveLimits& l) {
  py::dict out;
  for (const Axis a : kAllAxes) {
    if (!l[a]) continue;
    py::dict d;
    d["velocity"] = l[a]->velocity;
    d["acceleration"] = l[a]->acceleration;
    d["deceleration"] = l[a]->deceleration;
    d["jerk"] = l[a]->jerk;
    d["decel_jerk"] = l[a]->decel_jerk;
    out[py::str(std::string(to_string(a)))] = d;
  }
  return out;
}

// takt.stop: `takt stop` on a move or path file, its summary with the rows.
py::dict stop_of(const std::string& spec, std::optional<double> at, std::optional<double> every,
                 const std::optional<std::string>& cell_file, double rate) {
  if (at.has_value() == every.has_value()) throw InputError("give one of at= and every=");
  std::optional<Cell> cell;
  if (cell_file) cell = load_cell(*cell_file);
  const StoppableMotion motion = stoppable_motion(read_text_file(spec), spec, cell);
  if (at) return stop_at(motion.path, *at, motion.limits, rate);
  std::vector<StopReport> reports;
  {
    py::gil_scoped_release release;
    for (long long k = 0;; ++k) {
      const double t = double(k) * *every;
      if (t > motion.path.duration()) break;
      reports.push_back(stop_report(motion.path, t, motion.limits, rate));
    }
  }
  py::dict out = to_python(stop_sweep_json(reports, *every));
  py::array_t<double> stops({py::ssize_t(reports.size()), py::ssize_t(5)});
  auto a = stops.mutable_unchecked<2>();
  for (std::size_t k = 0; k < reports.size(); ++k) {
    const StopReport& r = reports[k];
    const std::array<double, 5> row{r.at, r.stop.stop_time, r.stop.min_slip_margin, r.axis_brake_time,
                                    r.axis_brake_min_slip_margin};
    for (std::size_t c = 0; c < 5; ++c) a(py::ssize_t(k), py::ssize_t(c)) = row[c];
  }
  out["rows"] = stops;
  return out;
}

namespace {

// takt.Path and takt.path: a path file's motion, its stop and its replan.
void bind_paths(py::module_& m) {
  py::class_<Path>(m, "Path", "An R-theta-Z path: rest-to-rest segments per axis (docs/cell-spec.md)")
      .def_property_readonly("duration", &Path::duration, "[s]")
      .def_property_readonly("start", [](const Path& p) { return point_of(p.start()); })
      .def_property_readonly("target", [](const Path& p) { return point_of(p.target()); })
      .def("at", &state_of<Path>, py::arg("t"), "The state at time t [s], as Move.at")
      .def("sample", &rows_of<Path>, py::arg("rate"), "An (N, 14) float64 array with `takt sample`'s columns")
      .def(
          "stop",
          [](const Path& p, double t, const py::object& limits, const std::optional<std::string>& cell,
             double rate) {
            const DriveLimits l = drive_limits_of(limits, cell, DriveLimits{});
            return stop_at(p, t, l, rate);
          },
          py::arg("t"), py::kw_only(), py::arg("limits") = py::none(), py::arg("cell") = py::none(),
          py::arg("rate") = 10000.0,
          "The fastest stop on the path requested at t [s], as `takt stop --at … --cell`: the drive limits "
          "from cell= (a cell file) or limits={axis: {...}}")
      .def(
          "replan",
          [](const Path& p, double t, const py::dict& target, const py::object& limits,
             const std::optional<std::string>& cell, const std::string& sync) {
            const DriveLimits l = drive_limits_of(limits, cell, p.limits_at(t));
            const auto how = value_of(kSyncs, sync);
            if (!how) throw InputError("sync must be time, phase or none (got " + sync + ")");
            const PolarPoint to = point_from(target, p.target());
            py::gil_scoped_release release;
            return replan(p, t, to, l, *how).move;
          },
          py::arg("t"), py::arg("target"), py::kw_only(), py::arg("limits") = py::none(),
          py::arg("cell") = py::none(), py::arg("sync") = "time",
          "A new move from the path's exact state at t [s] to target {r, theta, z} at rest, within the "
          "limits of the segments running at t (Path::limits_at), or the drive limits of cell= or "
          "limits={axis: {...}}, lowered as the wafer needs");
  m.def(
      "path", [](const std::string& file) { return load_path(file); }, py::arg("file"),
      "A path from a path file (docs/cell-spec.md, \"The path file\")");
}

}  // namespace

void bind_moves(py::module_& m) {
  py::class_<Move>(m, "Move", "A synchronized rest-to-rest R-theta-Z move (docs/move-spec.md)")
      .def_property_readonly("duration", &Move::duration, "travel time [s]")
      .def_property_readonly("sync", [](const Move& mv) { return std::string(name_of(kSyncs, mv.sync())); })
      .def_property_readonly("start", [](const Move& mv) { return point_of(mv.start()); })
      .def_property_readonly("target", [](const Move& mv) { return point_of(mv.target()); })
      .def(
          "at", &state_of<Move>, py::arg("t"),
          "The state at time t [s]: a dict with the CSV's columns after t (r, theta, z, their velocities and "
          "accelerations, wafer_x, wafer_y, wafer_acceleration, slip_margin)")
      .def("sample", &rows_of<Move>, py::arg("rate"),
           "An (N, 14) float64 array with the columns of `takt sample` on a move file, the last row at "
           "exactly "
           "the travel time")
      .def(
          "metrics", [](const Move& mv) { return to_python(move_metrics_json(mv)); },
          "The exact figures, keys as `takt evaluate` on a move file")
      .def_property_readonly(
          "limits", [](const Move& mv) { return limits_dict(mv.limits()); },
          "Each limit-driven axis' limits {axis: {velocity, acceleration, deceleration, jerk, decel_jerk}}")
      .def(
          "replan",
          [](const Move& mv, double t, const py::dict& target, const py::object& limits) {
            const DriveLimits l = drive_limits_of(limits, std::nullopt, mv.limits());
            const PolarPoint to = point_from(target, mv.target());
            py::gil_scoped_release release;
            return replan(mv, t, to, l).move;
          },
          py::arg("t"), py::arg("target"), py::arg("limits") = py::none(),
          "A new move from this one's exact state at t [s] to target {r, theta, z} (missing ones: this "
          "move's) at rest, synchronized as this one, within its limits (or limits={axis: {...}}) lowered "
          "by the common factor the wafer needs; its `limits` are the lowered ones (docs/move-spec.md)")
      .def(
          "stop",
          [](const Move& mv, double t, const py::object& limits, const std::optional<std::string>& cell,
             double rate) { return stop_at(Path(mv), t, drive_limits_of(limits, cell, mv.limits()), rate); },
          py::arg("t"), py::kw_only(), py::arg("limits") = py::none(), py::arg("cell") = py::none(),
          py::arg("rate") = 10000.0,
          "The fastest stop on the move's own path requested at t [s], as `takt stop --at`: summary.json's "
          "keys and `trajectory` (numpy (N, 14)); limits from the move's own, limits={axis: {...}} or a "
          "cell file")
      .def("__repr__", [](const Move& mv) {
        return "<takt.Move sync " + std::string(name_of(kSyncs, mv.sync())) + ", " +
               format_number(mv.duration()) + " s>";
      });
  m.def("stop", &stop_of, py::arg("spec"), py::kw_only(), py::arg("at") = py::none(),
        py::arg("every") = py::none(), py::arg("cell") = py::none(), py::arg("rate") = 10000.0,
        "`takt stop` on a move or path file (docs/move-spec.md): with at=T summary.json's keys and "
        "`trajectory` (numpy (N, 14), trajectory.csv's rows); with every=DT the sweep's keys and `rows` "
        "(numpy (N, 5), stops.csv's rows)");
  bind_paths(m);
  m.def("move", &move_of, py::arg("spec"),
        "A coordinated move from a move file's path or a dict of its tables (docs/move-spec.md)");
}

}  // namespace takt::python
