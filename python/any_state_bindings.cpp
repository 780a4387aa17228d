// takt.time_optimal_from and takt.solve: the time-optimal motion from any state to any state
// (docs/method.md, "Motion from any state"), one at a time or a numpy batch.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "python_json.hpp"
#include "takt/error.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/time_optimal_batch.hpp"

namespace py = pybind11;

namespace takt::python {
namespace {

// One named number of a dict's and where it goes.
struct Slot {
  const char* key;
  double* value;
};

// Each item of `d` into the slot of its key; another key is an error naming `name.key` and the keys.
void fill(const py::dict& d, const std::string& name, std::initializer_list<Slot> slots) {
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    const auto slot = std::find_if(slots.begin(), slots.end(), [&](const Slot& s) { return key == s.key; });
    if (slot == slots.end()) {
      std::string keys;
      for (const Slot& s : slots) keys += (keys.empty() ? "" : ", ") + std::string(s.key);
      throw InputError(name + "." + key + " is not one of " + name + "'s keys (" + keys + ")");
    }
    *slot->value = v.cast<double>();
  }
}

// A state from (position, velocity, acceleration), or a dict with those keys (missing ones 0).
State state_of(const py::object& value, const std::string& name) {
  State s;
  if (py::isinstance<py::dict>(value)) {
    fill(py::reinterpret_borrow<py::dict>(value), name,
         {{"position", &s.position}, {"velocity", &s.velocity}, {"acceleration", &s.acceleration}});
    return s;
  }
  const auto x = value.cast<std::vector<double>>();
  if (x.size() != 3) throw InputError(name + " must be (position, velocity, acceleration)");
  return {x[0], x[1], x[2], 0.0};
}

StateLimits limits_of(const py::dict& d) {
  StateLimits l;
  fill(d, "limits",
       {{"v_max", &l.v_max},
        {"v_min", &l.v_min},
        {"a_max", &l.a_max},
        {"a_min", &l.a_min},
        {"j_max", &l.j_max}});
  return l;
}

py::tuple state_tuple(const State& s) {
  return py::make_tuple(s.position, s.velocity, s.acceleration, s.jerk);
}

// The columns of a batch, in takt solve's order, and with the optional min_duration.
constexpr py::ssize_t kCaseColumns = 11;
constexpr py::ssize_t kCaseColumnsWithMinDuration = 12;

py::dict solve_batch(const py::array_t<double, py::array::c_style | py::array::forcecast>& cases,
                     int threads) {
  if (cases.ndim() != 2 ||
      (cases.shape(1) != kCaseColumns && cases.shape(1) != kCaseColumnsWithMinDuration)) {
    throw InputError(
        "cases must be an (N, 11) array: p0,v0,a0,pf,vf,af,v_max,v_min,a_max,a_min,j_max, or (N, 12) "
        "with min_duration last");
  }
  const bool with_min_duration = cases.shape(1) == kCaseColumnsWithMinDuration;
  const auto x = cases.unchecked<2>();
  std::vector<SolveCase> batch(size_t(cases.shape(0)));
  for (py::ssize_t i = 0; i < cases.shape(0); ++i) {
    batch[size_t(i)] = {{x(i, 0), x(i, 1), x(i, 2), 0.0},
                        {x(i, 3), x(i, 4), x(i, 5), 0.0},
                        {x(i, 6), x(i, 7), x(i, 8), x(i, 9), x(i, 10)},
                        with_min_duration ? x(i, 11) : 0.0};
  }
  std::vector<SolveOutcome> outcomes;
  {
    py::gil_scoped_release release;
    const int n = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    outcomes = solve_time_optimal(batch, n);
  }
  py::array_t<double> duration(py::ssize_t(outcomes.size())), brake(py::ssize_t(outcomes.size()));
  py::array_t<bool> ok(py::ssize_t(outcomes.size()));
  py::list messages;
  auto d = duration.mutable_unchecked<1>();
  auto b = brake.mutable_unchecked<1>();
  auto o = ok.mutable_unchecked<1>();
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const SolveOutcome& r = outcomes[i];
    d(py::ssize_t(i)) = r.ok() ? r.trajectory.duration() : std::numeric_limits<double>::quiet_NaN();
    b(py::ssize_t(i)) = r.ok() ? r.trajectory.brake_duration() : std::numeric_limits<double>::quiet_NaN();
    o(py::ssize_t(i)) = r.ok();
    messages.append(r.error);
  }
  py::dict out;
  out["duration"] = duration;
  out["brake_duration"] = brake;
  out["ok"] = ok;
  out["message"] = messages;
  return out;
}

}  // namespace

void bind_any_state(py::module_& m) {
  py::class_<JerkTrajectory>(m, "JerkTrajectory",
                             "A motion from any state: constant-jerk phases, the brake's first")
      .def_property_readonly("duration", &JerkTrajectory::duration, "[s]")
      .def_property_readonly("brake_duration", &JerkTrajectory::brake_duration, "[s], 0 without a brake")
      .def_property_readonly(
          "phases",
          [](const JerkTrajectory& t) {
            py::list phases;
            for (const JerkPhase& p : t.phases()) phases.append(py::make_tuple(p.duration, p.jerk));
            return phases;
          },
          "[(duration [s], jerk), ...], the brake's phases first")
      .def(
          "at", [](const JerkTrajectory& t, double time) { return state_tuple(t.at(time)); }, py::arg("t"),
          "(position, velocity, acceleration, jerk) at t [s]; past the end the target's acceleration is held")
      .def("__repr__", [](const JerkTrajectory& t) {
        return "<takt.JerkTrajectory " + format_number(t.duration()) + " s, brake " +
               format_number(t.brake_duration()) + " s>";
      });
  m.def(
      "time_optimal_from",
      [](const py::object& start, const py::object& target, const py::dict& limits,
         const std::optional<double>& min_duration) {
        return time_optimal_profile(state_of(start, "start"), state_of(target, "target"), limits_of(limits),
                                    min_duration.value_or(0.0));
      },
      py::arg("start"), py::arg("target"), py::arg("limits"), py::arg("min_duration") = py::none(),
      "The shortest motion from start to target, each (position, velocity, acceleration) or a dict of "
      "those, under limits = {'v_max', 'v_min', 'a_max', 'a_min', 'j_max'}; a start outside the limits "
      "brakes back inside first. With min_duration [s], the shortest that takes at least that long "
      "(exactly, unless no motion does)");
  m.def("solve", &solve_batch, py::arg("cases"), py::kw_only(), py::arg("threads") = 0,
        "A batch as takt solve: an (N, 11) array of p0,v0,a0,pf,vf,af,v_max,v_min,a_max,a_min,j_max "
        "rows, or (N, 12) with min_duration last, in; {'duration', 'brake_duration' (NaN where a case "
        "fails), 'ok', 'message'} out");
}

}  // namespace takt::python
