// The Python module `takt`: profiles, metrics, design, simulation, ILC and slip limits, with numpy
// arrays. Results come from the same library calls (and, for the JSON-shaped ones, the same key
// builders) as the `takt` command, so they are the command's numbers.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "python_json.hpp"
#include "takt/design/design_run.hpp"
#include "takt/error.hpp"
#include "takt/ilc/learning_control.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/physics/slip.hpp"
#include "takt/profile/sampling.hpp"
#include "takt/profile/scurve.hpp"
#include "takt/profile/shaped_profile.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"
#include "takt/report/result_json.hpp"
#include "takt/sim/settling_model.hpp"
#include "takt/sim/simulation.hpp"
#include "takt/spec/design_file.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/profile_file.hpp"
#include "takt/spec/robot_file.hpp"

namespace py = pybind11;
using takt::InputError;

namespace {

using takt::python::to_python;

// Keyword dictionaries mirror the spec's tables; unknown keys are errors as in a spec file.
class DictReader {
 public:
  DictReader(const py::dict& dict, std::string prefix) : dict_(dict), prefix_(std::move(prefix)) {}
  double number(const char* key) {
    used_.insert(key);
    if (!dict_.contains(key)) throw InputError(prefix_ + key + " is missing");
    return as_number(dict_[key], key);
  }
  std::optional<double> optional_number(const char* key) {
    used_.insert(key);
    if (!dict_.contains(key) || dict_[key].is_none()) return std::nullopt;
    return as_number(dict_[key], key);
  }
  std::vector<double> numbers(const char* key) {
    used_.insert(key);
    if (!dict_.contains(key)) throw InputError(prefix_ + key + " is missing");
    std::vector<double> out;
    for (const py::handle item : py::iterable(dict_[key])) out.push_back(as_number(item, key));
    return out;
  }
  std::string string(const char* key, const std::string& fallback) {
    used_.insert(key);
    if (!dict_.contains(key)) return fallback;
    return py::str(dict_[key]).cast<std::string>();
  }
  void reject_unknown() const {
    for (const auto& [key, value] : dict_) {
      const std::string name = py::str(key).cast<std::string>();
      if (!used_.count(name)) throw InputError("unknown key '" + prefix_ + name + "'");
    }
  }

 private:
  double as_number(py::handle value, const char* key) const {
    try {
      const double v = value.cast<double>();
      if (!std::isfinite(v)) throw InputError(prefix_ + key + " must be a finite number");
      return v;
    } catch (const py::cast_error&) {
      throw InputError(prefix_ + key + " must be a number");
    }
  }
  py::dict dict_;
  std::string prefix_;
  std::set<std::string> used_;
};

int integer(double value, const std::string& field) {
  if (value != std::floor(value)) throw InputError(field + " must be a whole number");
  return int(value);
}

takt::RampShape ramp_shape(const py::dict& d, const std::string& name) {
  DictReader r(d, name + ".");
  takt::RampShape shape{integer(r.number("degree"), name + ".degree"), r.number("time"), r.numbers("ratios")};
  r.reject_unknown();
  return shape;
}

takt::SCurveRamp scurve_ramp(const py::dict& d, const std::string& name) {
  DictReader r(d, name + ".");
  takt::SCurveRamp ramp{r.number("time"),
                        r.optional_number("jerk_fraction").value_or(takt::kDefaultJerkFraction)};
  r.reject_unknown();
  return ramp;
}

takt::Profile shaped(takt::Profile base, const std::optional<py::dict>& shaper) {
  if (!shaper) return base;
  DictReader r(*shaper, "shaper.");
  const std::string kind = r.string("kind", "zv");
  takt::InputShaper s;
  s.kind = takt::parse_shaper_kind(kind, "shaper.kind");
  if (s.kind == takt::InputShaper::Kind::kImpulses) {
    s = takt::impulse_shaper(r.numbers("times"), r.numbers("amplitudes"));
  } else {
    s.frequency = r.number("frequency");
    s.damping = r.optional_number("damping").value_or(0.0);
    s.tolerance = r.optional_number("tolerance").value_or(s.tolerance);
  }
  r.reject_unknown();
  return takt::Profile(takt::ShapedProfile(std::make_shared<const takt::Profile>(std::move(base)), s));
}

takt::MotionLimits motion_limits(double velocity, double acceleration, std::optional<double> deceleration,
                                 std::optional<double> jerk, std::optional<double> decel_jerk) {
  takt::MotionLimits l{.velocity = velocity,
                       .acceleration = acceleration,
                       .deceleration = deceleration.value_or(acceleration)};
  if (jerk) {
    l.jerk = *jerk;
    l.decel_jerk = decel_jerk.value_or(*jerk);
  }
  return l;
}

py::array_t<double> matrix(std::size_t rows, std::size_t columns) {
  return py::array_t<double>({py::ssize_t(rows), py::ssize_t(columns)});
}

py::array_t<double> sample_array(const takt::Profile& p, double rate) {
  const std::size_t n = takt::sample_count(p, rate, "rate");
  if (double(n) > takt::kMaxSamples)
    throw InputError("rate gives more than " + takt::format_number(takt::kMaxSamples) + " samples");
  py::array_t<double> out = matrix(n, 5);
  auto a = out.mutable_unchecked<2>();
  py::ssize_t k = 0;
  {
    py::gil_scoped_release release;
    takt::for_each_sample(p, rate, [&](double t, const takt::State& s) {
      a(k, 0) = t;
      a(k, 1) = s.position;
      a(k, 2) = s.velocity;
      a(k, 3) = s.acceleration;
      a(k, 4) = s.jerk;
      ++k;
    });
  }
  return out;
}

takt::RobotModel robot_of(const std::optional<std::string>& path) {
  return path ? takt::load_robot_spec(*path) : takt::default_robot();
}

// A design's outputs for Python: the front as an array with its column names, the knee as a profile.
struct Design {
  std::string name;
  std::vector<std::string> columns;
  py::array_t<double> front;
  std::optional<py::array_t<double>> decel_front;
  takt::Profile knee;
  std::size_t knee_index;
  double hypervolume;
  std::string method;
  takt::Profile best;  // the smallest f1 (move-and-settle designs: best.toml's profile, shaper included)
};

py::array_t<double> front_array(const takt::FrontTable& t) {
  py::array_t<double> out = matrix(t.rows.size(), t.columns.size());
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    for (std::size_t j = 0; j < t.columns.size(); ++j) a(py::ssize_t(i), py::ssize_t(j)) = t.rows[i][j];
  }
  return out;
}

Design design_of(const takt::DesignSpec& spec, const std::string& source, const std::string& name) {
  std::optional<takt::DesignRun> run;
  const takt::RobotModel robot = takt::design_robot(spec, source);
  {
    py::gil_scoped_release release;
    run.emplace(takt::run_design(spec, robot, source));
  }
  Design d{name,
           run->front.columns,
           front_array(run->front),
           std::nullopt,
           run->knee,
           run->result.knee,
           run->result.hypervolume,
           run->method,
           run->best_profile};
  if (run->decel_front) d.decel_front = front_array(*run->decel_front);
  return d;
}

// The module's doc and takt.InputError (a ValueError) for every bad input.
void register_errors(py::module_& m) {
  m.doc() = "takt: motion profiles for wafer-transfer robots (design, exact metrics, simulation, ILC)";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    }
  });
}

// takt.Profile: a profile from a spec file, its state at t, samples, metrics, spec text.
void bind_profile(py::module_& m) {
  py::class_<takt::Profile>(m, "Profile", "A rest-to-rest 1-DoF move (any kind)")
      .def_static(
          "from_file", [](const std::string& path) { return takt::load_profile_spec(path); }, py::arg("path"),
          "The profile a TOML spec file describes (docs/profile-spec.md)")
      .def_property_readonly("kind",
                             [](const takt::Profile& p) { return std::string(takt::to_string(p.kind())); })
      .def_property_readonly("duration", &takt::Profile::duration, "travel time [s]")
      .def_property_readonly("distance", &takt::Profile::distance)
      .def(
          "at",
          [](const takt::Profile& p, double t) {
            const takt::State s = p.at(t);
            return py::make_tuple(s.position, s.velocity, s.acceleration, s.jerk);
          },
          py::arg("t"), "(position, velocity, acceleration, jerk) at time t [s]")
      .def(
          "sample", &sample_array, py::arg("rate"),
          "An (N, 5) float64 array: t, position, velocity, acceleration, jerk at t = k/rate, the last row at "
          "exactly the travel time (the rows of `takt sample`)")
      .def(
          "metrics", [](const takt::Profile& p) { return to_python(takt::metrics_json(p)); },
          "The exact figures, keys as `takt evaluate`")
      .def(
          "to_spec",
          [](const takt::Profile& p) {
            if (!p.bezier()) throw InputError("to_spec: only Bezier profiles are written as specs");
            return takt::format_profile_spec(*p.bezier());
          },
          "The TOML profile spec of a Bezier profile")
      .def("__repr__", [](const takt::Profile& p) {
        return "<takt.Profile " + std::string(takt::to_string(p.kind())) + ", " +
               takt::format_number(p.distance()) + " in " + takt::format_number(p.duration()) + " s>";
      });
}

// The profile makers, by keywords: bezier, scurve, time_optimal, trapezoid.
void bind_profile_kinds(py::module_& m) {
  m.def(
      "bezier",
      [](double distance, double velocity, const py::dict& accel, const std::optional<py::dict>& decel,
         const std::optional<py::dict>& shaper) {
        std::optional<takt::RampShape> down;
        if (decel) down = ramp_shape(*decel, "decel");
        return shaped(
            takt::Profile(takt::BezierProfile(distance, velocity, ramp_shape(accel, "accel"), down)), shaper);
      },
      py::kw_only(), py::arg("distance"), py::arg("velocity"), py::arg("accel"),
      py::arg("decel") = py::none(), py::arg("shaper") = py::none(),
      "Bezier accel ramp, cruise, Bezier decel ramp (a mirror of accel when decel is None); accel = "
      "{'degree': 5, "
      "'time': x1, 'ratios': [...]}");
  m.def(
      "scurve",
      [](double distance, double velocity, const py::dict& accel, const std::optional<py::dict>& decel,
         const std::optional<py::dict>& shaper) {
        std::optional<takt::SCurveRamp> down;
        if (decel) down = scurve_ramp(*decel, "decel");
        return shaped(
            takt::Profile(takt::ProfileKind::kSCurve,
                          takt::scurve_profile(distance, velocity, scurve_ramp(accel, "accel"), down)),
            shaper);
      },
      py::kw_only(), py::arg("distance"), py::arg("velocity"), py::arg("accel"),
      py::arg("decel") = py::none(), py::arg("shaper") = py::none(),
      "The paper's S-curve comparator: trapezoidal acceleration; accel = {'time': T, 'jerk_fraction': r}");
  m.def(
      "time_optimal",
      [](double distance, double velocity, double acceleration, std::optional<double> deceleration,
         double jerk, std::optional<double> decel_jerk, const std::optional<py::dict>& shaper) {
        return shaped(takt::Profile(takt::ProfileKind::kTimeOptimal,
                                    takt::time_optimal_profile(
                                        distance, motion_limits(velocity, acceleration, deceleration, jerk,
                                                                decel_jerk))),
                      shaper);
      },
      py::kw_only(), py::arg("distance"), py::arg("velocity"), py::arg("acceleration"),
      py::arg("deceleration") = py::none(), py::arg("jerk"), py::arg("decel_jerk") = py::none(),
      py::arg("shaper") = py::none(),
      "The shortest jerk-limited move under the limits (deceleration defaults to "
      "acceleration, decel_jerk to jerk)");
  m.def(
      "trapezoid",
      [](double distance, double velocity, double acceleration, std::optional<double> deceleration,
         const std::optional<py::dict>& shaper) {
        return shaped(takt::Profile(takt::ProfileKind::kTrapezoid,
                                    takt::trapezoid_profile(
                                        distance, motion_limits(velocity, acceleration, deceleration,
                                                                std::nullopt, std::nullopt))),
                      shaper);
      },
      py::kw_only(), py::arg("distance"), py::arg("velocity"), py::arg("acceleration"),
      py::arg("deceleration") = py::none(), py::arg("shaper") = py::none(),
      "The trapezoidal velocity profile at the limits (unbounded jerk)");
}

// takt.Design and takt.design(path).
void bind_design(py::module_& m) {
  py::class_<Design>(m, "Design", "A design's strict Pareto front and its knee")
      .def_readonly("name", &Design::name)
      .def_readonly("columns", &Design::columns, "the front's columns (those of pareto.csv)")
      .def_readonly("front", &Design::front, "(n, columns) float64 array, by travel time")
      .def_readonly("decel_front", &Design::decel_front,
                    "the paper's method: the decel front (decel_pareto.csv)")
      .def_readonly("knee", &Design::knee, "the knee as a Profile")
      .def_readonly("knee_index", &Design::knee_index)
      .def_readonly("hypervolume", &Design::hypervolume)
      .def_readonly("method", &Design::method)
      .def_readonly("best", &Design::best, "the smallest f1 as a Profile (a shaped one keeps its shaper)");
  m.def(
      "design",
      [](const std::string& path) -> py::object {
        if (takt::is_move_text(takt::read_text_file(path))) return takt::python::move_design_of(path);
        const takt::DesignInput input = takt::load_design_input(path);
        if (!input.batch) return py::cast(design_of(input.moves.front().spec, path, ""));
        py::dict out;
        for (const auto& move : input.moves)
          out[py::str(move.name)] = design_of(move.spec, path + ": move \"" + move.name + "\"", move.name);
        return out;
      },
      py::arg("path"),
      "Run the design spec at path (docs/design-spec.md); a batch gives {name: Design}; a move design "
      "(kind = \"move\", docs/move-spec.md) gives summary.json's keys with best (a Move) and best_spec");
}

// takt.simulate and takt.move_and_settle.
void bind_simulation(py::module_& m) {
  m.def(
      "simulate",
      [](const takt::Profile& profile, const std::optional<std::string>& robot, bool timeseries) {
        const takt::RobotModel model = robot_of(robot);
        std::optional<takt::SimulationResult> r;
        {
          py::gil_scoped_release release;
          r.emplace(takt::simulate(profile, model, timeseries));
        }
        py::dict out = to_python(takt::simulation_json(*r));
        if (timeseries) {
          py::array_t<double> a = matrix(r->timeseries.size(), 6);
          auto v = a.mutable_unchecked<2>();
          for (std::size_t k = 0; k < r->timeseries.size(); ++k) {
            const auto& s = r->timeseries[k];
            const double row[6] = {s.t, s.command, s.encoder, s.tracking_error, s.tip, s.wafer_slip};
            for (int c = 0; c < 6; ++c) v(py::ssize_t(k), c) = row[c];
          }
          out["timeseries"] = a;
        }
        return out;
      },
      py::arg("profile"), py::arg("robot") = py::none(), py::kw_only(), py::arg("timeseries") = false,
      "Run the profile on the robot (a robot file path; None: the built-in robot); keys as `takt simulate`, "
      "with timeseries=True also an (N, 6) array t, command, encoder, tracking_error, tip, wafer_slip");

  m.def(
      "move_and_settle",
      [](const takt::Profile& profile, const std::optional<std::string>& robot) {
        const takt::SettlingPrediction p = takt::SettlingModel(robot_of(robot)).predict(profile);
        py::dict out;
        out["travel_time"] = p.travel_time;
        out["settling_time"] = p.settling_time ? py::cast(*p.settling_time) : py::none();
        out["envelope_settling"] = p.envelope_settling;
        out["residual_amplitude"] = p.residual_amplitude;
        out["move_and_settle"] = p.move_and_settle();
        return out;
      },
      py::arg("profile"), py::arg("robot") = py::none(),
      "Move-and-settle by the settling model (convolution, no time stepping, no laser noise): travel_time, "
      "settling_time (None past the window), envelope_settling, residual_amplitude, move_and_settle");
}

// takt.ilc.
void bind_ilc(py::module_& m) {
  m.def(
      "ilc",
      [](const takt::Profile& profile, const std::optional<std::string>& robot, int iterations, double gain,
         double cutoff) {
        const takt::RobotModel model = robot_of(robot);
        const takt::IlcSettings settings{gain, cutoff, iterations};
        settings.validate();
        std::optional<takt::IlcRun> run;
        {
          py::gil_scoped_release release;
          run.emplace(takt::run_ilc(profile, model, settings));
        }
        py::list iterations_out;
        for (const auto& it : run->iterations) {
          py::dict d;
          d["rms_error"] = it.rms_error;
          d["max_error"] = it.max_error;
          d["settling_time"] = it.settling_time ? py::cast(*it.settling_time) : py::none();
          iterations_out.append(d);
        }
        py::dict out;
        out["status"] = run->status;
        out["converged"] = run->converged;
        out["convergence_bound"] = run->convergence_bound;
        out["iterations"] = iterations_out;
        py::array_t<double> input(py::ssize_t(run->input.size()));
        std::copy(run->input.begin(), run->input.end(), input.mutable_data());
        out["input"] = input;
        return out;
      },
      py::arg("profile"), py::arg("robot") = py::none(), py::kw_only(),
      py::arg("iterations") = takt::IlcSettings{}.iterations, py::arg("gain") = takt::IlcSettings{}.gain,
      py::arg("cutoff") = takt::IlcSettings{}.cutoff,
      "Frequency-domain ILC of the profile's input on the simulated robot: status, per-iteration errors and "
      "settling, and the learned input (t = k/rate)");
}

// takt.slip_limits.
void bind_slip_limits(py::module_& m) {
  m.def(
      "slip_limits",
      [](double friction_coefficient, double safety_factor, std::optional<double> tilt_accel_deg,
         std::optional<double> tilt_decel_deg, std::optional<double> wafer_mass, std::optional<double> drag) {
        takt::SlipLimits l;
        if (tilt_accel_deg || tilt_decel_deg || wafer_mass || drag) {
          if (!wafer_mass) throw InputError("wafer_mass is missing (Eq 12-13 need it)");
          l = takt::tilt_slip_limits({.friction_coefficient = friction_coefficient,
                                      .mass = *wafer_mass,
                                      .tilt_accel_deg = tilt_accel_deg.value_or(0.0),
                                      .tilt_decel_deg = tilt_decel_deg.value_or(0.0),
                                      .drag = drag.value_or(0.0)},
                                     safety_factor);
        } else {
          l = takt::friction_slip_limits(friction_coefficient, safety_factor);
        }
        py::dict out;
        out["acceleration"] = l.acceleration;
        out["deceleration"] = l.deceleration;
        return out;
      },
      py::kw_only(), py::arg("friction_coefficient"), py::arg("safety_factor") = takt::kDefaultSafetyFactor,
      py::arg("tilt_accel_deg") = py::none(), py::arg("tilt_decel_deg") = py::none(),
      py::arg("wafer_mass") = py::none(), py::arg("drag") = py::none(),
      "Slip acceleration limits [mm/s^2]: Eq 6 (mu g / SF), or with tilt / drag Eq 12-13 over SF");
}

}  // namespace

PYBIND11_MODULE(_takt, m) {
  register_errors(m);
  bind_profile(m);
  bind_profile_kinds(m);
  bind_design(m);
  takt::python::bind_moves(m);
  takt::python::bind_cells(m);
  takt::python::bind_any_state(m);
  bind_simulation(m);
  bind_ilc(m);
  bind_slip_limits(m);
  takt::python::bind_sweeps(m);
}
