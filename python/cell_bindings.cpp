// takt.transfer and takt.cycle: a cell file's path or a dict of its tables (docs/cell-spec.md), with
// the numbers of `takt transfer` and `takt cycle` and their trajectories as arrays.
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "python_json.hpp"
#include "takt/cell/cycle.hpp"
#include "takt/cell/transfer_design.hpp"
#include "takt/error.hpp"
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

py::object cycle_of(const py::object& spec, const std::vector<std::string>& route, unsigned seed, int threads,
                    std::optional<int> population, std::optional<int> generations) {
  const Cell cell = cell_of(spec);
  const OptimizerOptions o = search_of(seed, threads, population, generations);
  std::optional<CycleResult> c;
  {
    py::gil_scoped_release release;
    c.emplace(design_cycle(cell, route, o));
  }
  py::dict out = to_python(cycle_json(*c, o));
  out["trajectory"] = rows_of(Path(c->trajectory), cell.arm.rate);
  return out;
}

}  // namespace

void bind_cells(py::module_& m) {
  m.def("transfer", &transfer_of, py::arg("cell"), py::arg("from_"), py::arg("to"), py::arg("seed") = 1,
        py::arg("threads") = 0, py::arg("population") = py::none(), py::arg("generations") = py::none(),
        "The fastest transfer between two stations of a cell (a cell file's path or a dict of its tables): "
        "the keys of `takt transfer`'s summary.json, 'trajectory' (an (N, 14) array with the move CSV's "
        "columns at the cell's rate) and 'path_spec' (the path file)");
  m.def("cycle", &cycle_of, py::arg("cell"), py::arg("route"), py::arg("seed") = 1, py::arg("threads") = 0,
        py::arg("population") = py::none(), py::arg("generations") = py::none(),
        "A single-blade robot's cycle over a route (a list of station names): the keys of `takt cycle`'s "
        "cycle.json and 'trajectory' (one robot cycle as an (N, 14) array)");
}

}  // namespace takt::python
