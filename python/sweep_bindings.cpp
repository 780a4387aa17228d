// The sweep's library calls under takt.sweep (python/takt/sweep.py): lay out a sweep's cases, run
// one case (what each Dask worker calls), and gather the results: the same functions as `takt sweep`.
#include <pybind11/stl.h>

#include <sstream>
#include <string>

#include "python_json.hpp"
#include "takt/error.hpp"
#include "takt/sweep/sweep_run.hpp"

namespace py = pybind11;

namespace takt::python {
namespace {

constexpr const char* kDictSource = "sweep.toml";  // a dict's relative paths start in the working folder

// A sweep file's path, or a dict holding what the file would.
SweepSpec spec_of(const py::object& spec) {
  if (py::isinstance<py::dict>(spec)) {
    std::ostringstream text;
    text << to_toml(py::reinterpret_borrow<py::dict>(spec), "");
    return parse_sweep_spec(text.str(), std::filesystem::current_path() / kDictSource);
  }
  return load_sweep_spec(py::str(spec).cast<std::string>());
}

SweepValue value_of(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) return v.cast<long long>();
  if (py::isinstance<py::float_>(v)) return v.cast<double>();
  return py::str(v).cast<std::string>();
}

py::object python_value(const SweepValue& v) {
  return std::visit([](const auto& x) { return py::cast(x); }, v);
}

py::dict run_dict(const CaseRun& run, bool complete) {
  py::list args;
  for (const SweepArg& a : run.args) args.append(py::make_tuple(a.name, python_value(a.value)));
  py::dict d;
  d["command"] = run.command;
  d["file"] = run.file.string();
  d["folder"] = run.folder.string();
  d["args"] = args;
  d["working_folder"] = run.working_folder.string();
  d["timeout"] = run.timeout ? py::cast(*run.timeout) : py::none();
  d["executable"] = run.executable.string();
  d["complete"] = complete;
  return d;
}

CaseRun run_of(const py::dict& d) {
  CaseRun run;
  run.command = d["command"].cast<std::string>();
  run.file = d["file"].cast<std::string>();
  run.folder = d["folder"].cast<std::string>();
  for (const py::handle& a : d["args"]) {
    const py::tuple pair = py::reinterpret_borrow<py::tuple>(a);
    run.args.push_back({pair[0].cast<std::string>(), value_of(pair[1])});
  }
  run.working_folder = d["working_folder"].cast<std::string>();
  if (!d["timeout"].is_none()) run.timeout = d["timeout"].cast<double>();
  run.executable = d["executable"].cast<std::string>();
  return run;
}

}  // namespace

void bind_sweeps(py::module_& m) {
  m.def(
      "_sweep_plan",
      [](const py::object& spec, const std::string& out, const std::string& executable) {
        const SweepPlan plan = prepare_sweep(spec_of(spec), out, executable);
        py::list runs;
        for (std::size_t i = 0; i < plan.runs.size(); ++i)
          runs.append(run_dict(plan.runs[i], plan.outcomes[i].has_value()));
        return runs;
      },
      py::arg("spec"), py::arg("out"), py::arg("executable"),
      "Writes OUT/cases/NNNN/case.toml for every case; each case's run as a dict (docs/sweep-spec.md)");
  m.def(
      "_run_case",
      [](const py::dict& run) {
        const CaseRun r = run_of(run);
        CaseOutcome outcome;
        {
          const py::gil_scoped_release release;
          outcome = run_case(r);
        }
        return py::make_tuple(outcome.ok, outcome.message);
      },
      py::arg("run"), "Runs one case as `takt sweep` does; (ok, message)");
  m.def(
      "_sweep_finish",
      [](const py::object& spec, const std::string& out, double wall_time, bool with_figures) {
        const SweepSpec s = spec_of(spec);
        const SweepPlan plan = plan_sweep(s, out, "takt");  // each outcome read back from its done.json
        const std::vector<CaseResult> results = gather_results(s, plan);
        write_sweep_results(s, results, wall_time, out, with_figures);
        return to_python(results_records(s, results));
      },
      py::arg("spec"), py::arg("out"), py::arg("wall_time"), py::arg("with_figures"),
      "Reads every case's outputs back and writes OUT/results.csv, OUT/sweep.json and OUT/report/; the rows");
}

}  // namespace takt::python
