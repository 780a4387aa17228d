// takt.transfer and takt.cycle: a cell file's path or a dict of its tables (docs/cell-spec.md), with
// the numbers of `takt transfer` and `takt cycle` and their trajectories as arrays; takt.kinematics:
// the cell's arm linkage.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "python_json.hpp"
#include "takt/cell/cycle.hpp"
#include "takt/cell/lot.hpp"
#include "takt/cell/swap_design.hpp"
#include "takt/cell/transfer_design.hpp"
#include "takt/error.hpp"
#include "takt/export/blade_csv.hpp"
#include "takt/export/move_csv.hpp"
#include "takt/kinematics/arm_kinematics.hpp"
#include "takt/report/cell_json.hpp"
#include "takt/spec/cell_file.hpp"
#include "takt/spec/path_file.hpp"

namespace py = pybind11;

namespace takt::python {
namespace {

constexpr std::string_view kCellDictSource = "cell";

Cell cell_of(const py::object& spec) {
  if (py::isinstance<py::dict>(spec))
    return read_cell_spec(to_toml(py::reinterpret_borrow<py::dict>(spec), ""), kCellDictSource);
  return load_cell(spec.cast<std::string>());
}

OptimizerOptions search_of(unsigned seed, int threads, std::optional<int> population,
                           std::optional<int> generations) {
  OptimizerOptions o = default_transfer_optimizer();
  o.seed = seed;
  o.threads = threads > 0
                  ? threads
                  : std::clamp(int(std::thread::hardware_concurrency()), 1, OptimizerOptions::kMaxThreads);
  if (population) o.population = *population;
  if (generations) o.generations = *generations;
  return o;
}

py::object transfer_of(const py::object& spec, const std::string& from, const std::string& to, unsigned seed,
                       int threads, std::optional<int> population, std::optional<int> generations) {
  const Cell cell = cell_of(spec);
  const OptimizerOptions o = search_of(seed, threads, population, generations);
  const TransferLeg leg =
      plan_leg(cell, cell.station(from, "from_"), cell.station(to, "to"), true, std::nullopt, "to");
  std::optional<TransferDesign> d;
  {
    py::gil_scoped_release release;
    d.emplace(design_transfer(cell, leg, o));
  }
  py::dict out = to_python(transfer_summary_json(*d, o));
  out["trajectory"] = rows_of(Path(d->designed.path), cell.arm.rate);
  out["path_spec"] = format_path_spec(d->designed.path);
  return out;
}

// A dual-blade trajectory.csv's rows (both blades' columns) at the cell's rate and at its end.
py::array_t<double> blade_rows_of(const BladePaths& paths, const BladeSpans& spans, double rate) {
  const Path a(paths.a), b(paths.b);
  const double end = std::max(a.duration(), b.duration());
  std::vector<std::array<double, kBladeCsvColumns>> rows;
  for (long long k = 0; double(k) / rate < end; ++k) rows.push_back(blade_row(a, b, spans, double(k) / rate));
  rows.push_back(blade_row(a, b, spans, end));
  py::array_t<double> out({py::ssize_t(rows.size()), py::ssize_t(kBladeCsvColumns)});
  auto m = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (std::size_t c = 0; c < kBladeCsvColumns; ++c) m(py::ssize_t(k), py::ssize_t(c)) = rows[k][c];
  }
  return out;
}

py::object swap_of(const py::object& spec, const std::string& station, unsigned seed, int threads,
                   std::optional<int> population, std::optional<int> generations) {
  const Cell cell = cell_of(spec);
  const OptimizerOptions o = search_of(seed, threads, population, generations);
  const SwapLeg leg = plan_swap(cell, station, "station");
  std::optional<SwapDesign> d;
  {
    py::gil_scoped_release release;
    d.emplace(design_swap(cell, leg, o));
  }
  py::dict out = to_python(swap_summary_json(cell, *d, o));
  const BladeSpans carried = carried_spans(d->designed);
  out["trajectory"] = blade_rows_of(d->designed.path, carried, cell.arm.rate);
  out["path_spec"] = format_blade_path_spec(d->designed.path, carried);
  return out;
}

// gantt.csv's rows: resource, start, end, activity and wafer (None for none).
py::list gantt_rows(const std::vector<GanttActivity>& activities) {
  py::list out;
  for (const GanttActivity& a : activities) {
    py::dict row;
    row["resource"] = a.resource;
    row["start"] = a.start;
    row["end"] = a.end;
    row["activity"] = a.activity;
    row["wafer"] = a.wafer ? py::object(py::int_(*a.wafer)) : py::object(py::none());
    out.append(row);
  }
  return out;
}

py::object cycle_of(const py::object& spec, const std::vector<std::string>& route, unsigned seed, int threads,
                    std::optional<int> population, std::optional<int> generations,
                    const std::string& sequence) {
  const Cell cell = cell_of(spec);
  const OptimizerOptions o = search_of(seed, threads, population, generations);
  const Sequence order = choose(kSequenceNames, sequence, "sequence");
  std::optional<CycleResult> c;
  {
    py::gil_scoped_release release;
    c.emplace(design_cycle(cell, route, o, {}, order));
  }
  py::dict out = to_python(cycle_json(*c, o));
  out["trajectory"] = c->blade_trajectory ? blade_rows_of(*c->blade_trajectory, c->carried, cell.arm.rate)
                                          : rows_of(Path(c->trajectory), cell.arm.rate);
  out["gantt"] = gantt_rows(c->gantt);
  return out;
}

py::object lot_of(const py::object& spec, const std::vector<std::string>& route, int wafers, unsigned seed,
                  int threads, std::optional<int> population, std::optional<int> generations,
                  const std::string& sequence) {
  const Cell cell = cell_of(spec);
  const OptimizerOptions o = search_of(seed, threads, population, generations);
  const Sequence order = choose(kSequenceNames, sequence, "sequence");
  std::optional<LotResult> lot;
  {
    py::gil_scoped_release release;
    lot.emplace(run_lot(cell, route, wafers, o, {}, order));
  }
  py::dict out = to_python(lot_json(*lot, o));
  out["gantt"] = gantt_rows(lot->gantt);
  return out;
}

// The motors' states of a trajectory's rows (the move CSV's columns): t, then motor 1 and 2's angle,
// velocity and acceleration (its columns have no jerk).
py::array_t<double> motor_states_of(const Kinematics& k, const py::array_t<double>& trajectory) {
  constexpr py::ssize_t kT = 0, kR = 1, kTheta = 2, kRVelocity = 4, kThetaVelocity = 5, kRAcceleration = 7,
                        kThetaAcceleration = 8, kColumns = 7;
  const auto rows = trajectory.unchecked<2>();
  if (rows.shape(1) < py::ssize_t(kMoveCsvColumns))
    throw InputError("trajectory: needs the move CSV's " + std::to_string(kMoveCsvColumns) +
                     " columns (got " + std::to_string(rows.shape(1)) + ")");
  py::array_t<double> out({rows.shape(0), kColumns});
  auto o = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < rows.shape(0); ++i) {
    if (!k.reaches(rows(i, kR)))
      throw InputError("trajectory: r = " + format_number(rows(i, kR)) +
                       " mm at t = " + format_number(rows(i, kT)) + " s is beyond the arm's reach");
    const JointJets q =
        k.motor_jets({{rows(i, kR), rows(i, kRVelocity), rows(i, kRAcceleration), 0.0},
                      {rows(i, kTheta), rows(i, kThetaVelocity), rows(i, kThetaAcceleration), 0.0}});
    o(i, 0) = rows(i, kT);
    for (py::ssize_t d = 0; d < 3; ++d) {
      o(i, 1 + 2 * d) = q.first[std::size_t(d)];
      o(i, 2 + 2 * d) = q.second[std::size_t(d)];
    }
  }
  return out;
}

}  // namespace

void bind_cells(py::module_& m) {
  py::class_<Kinematics>(m, "Kinematics",
                         "A cell's arm linkage (docs/cell-spec.md, \"Kinematics\"): the map between its two "
                         "motors' angles and the hand's (r, θ)")
      .def_property_readonly("kind", [](const Kinematics& k) { return std::string(to_string(k.kind())); })
      .def_property_readonly("reach", &Kinematics::reach, "the largest r [mm]")
      .def_property_readonly("folded_radius", &Kinematics::folded_radius,
                             "the least r, folded (excluded) [mm]")
      .def_property_readonly("least_fold", &Kinematics::least_fold, "the straightest fold β [rad]")
      .def(
          "forward",
          [](const Kinematics& k, double q1, double q2) {
            return k.forward({q1, q2});
          },
          py::arg("q1"), py::arg("q2"), "(r [mm], θ [rad]) of the motor angles")
      .def(
          "inverse",
          [](const Kinematics& k, double r, double theta) {
            if (!k.reaches(r)) throw InputError("r: " + format_number(r) + " mm is beyond the arm's reach");
            return k.inverse({r, theta});
          },
          py::arg("r"), py::arg("theta"), "the motor angles (q1, q2) [rad] that put the hand at (r, θ)")
      .def(
          "jacobian",
          [](const Kinematics& k, double q1, double q2) {
            return k.jacobian({q1, q2});
          },
          py::arg("q1"), py::arg("q2"), "∂(r, θ)/∂(q1, q2) as rows")
      .def("motor_states", &motor_states_of, py::arg("trajectory"),
           "The motors' states of a trajectory (an (N, 14) array with the move CSV's columns, as "
           "takt.transfer gives): an (N, 7) array of t, motor1, motor2, motor1_velocity, motor2_velocity, "
           "motor1_acceleration, motor2_acceleration");
  m.def(
      "kinematics", [](const py::object& cell) { return cell_of(cell).kinematics; }, py::arg("cell"),
      "The arm linkage of a cell (a cell file's path or a dict of its tables)");
  m.def("transfer", &transfer_of, py::arg("cell"), py::arg("from_"), py::arg("to"), py::arg("seed") = 1,
        py::arg("threads") = 0, py::arg("population") = py::none(), py::arg("generations") = py::none(),
        "The fastest transfer between two stations of a cell (a cell file's path or a dict of its tables): "
        "the keys of `takt transfer`'s summary.json, 'trajectory' (an (N, 14) array with the move CSV's "
        "columns at the cell's rate) and 'path_spec' (the path file)");
  m.def("cycle", &cycle_of, py::arg("cell"), py::arg("route"), py::arg("seed") = 1, py::arg("threads") = 0,
        py::arg("population") = py::none(), py::arg("generations") = py::none(),
        py::arg("sequence") = "backward",
        "The robot's steady cycle over a route (a list of step names) in a sequence ('backward', 'swap' or "
        "'auto'): the keys of `takt cycle`'s cycle.json, 'trajectory' (the period's legs back to back as an "
        "(N, 14) array) and 'gantt' (gantt.csv's rows as dicts)");
  m.def("swap", &swap_of, py::arg("cell"), py::arg("station"), py::arg("seed") = 1, py::arg("threads") = 0,
        py::arg("population") = py::none(), py::arg("generations") = py::none(),
        "A dual-blade robot's fastest swap at a station: the keys of `takt swap`'s summary.json, "
        "'trajectory' (an (N, 17) array with trajectory.csv's columns) and 'path_spec' (swap.toml)");
  m.def("lot", &lot_of, py::arg("cell"), py::arg("route"), py::arg("wafers") = 25, py::arg("seed") = 1,
        py::arg("threads") = 0, py::arg("population") = py::none(), py::arg("generations") = py::none(),
        py::arg("sequence") = "backward",
        "One lot of `wafers` through a route from an empty tool until the last wafer is back: the keys of "
        "`takt lot`'s lot.json and 'gantt' (gantt.csv's rows as dicts)");
}

}  // namespace takt::python
