#pragma once
// Shared by the module's binding files: JSON results as Python objects.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include <nlohmann/json.hpp>
#include <string>

namespace takt::python {

/// nlohmann JSON → Python objects, through the json module: the same keys and values the command prints.
inline pybind11::object to_python(const nlohmann::ordered_json& j) {
  return pybind11::module_::import("json").attr("loads")(j.dump());
}

/// A dict of a file's tables (nested dicts, lists of numbers, of pairs or of dicts) as the TOML table
/// the file would hold; InputError naming the key (after `prefix`) of a value TOML cannot hold.
toml::table to_toml(const pybind11::dict& d, const std::string& prefix);

/// The rows of `takt sample` on a move or a path as an (N, 14) float64 array.
template <class Motion>
pybind11::array_t<double> rows_of(const Motion& motion, double rate);

/// Binds the sweep's calls under takt._takt (python/sweep_bindings.cpp).
void bind_sweeps(pybind11::module_& m);

/// Binds takt.transfer and takt.cycle (python/cell_bindings.cpp).
void bind_cells(pybind11::module_& m);

/// Binds takt.Move, takt.move and the move design (python/move_bindings.cpp).
void bind_moves(pybind11::module_& m);
/// takt.JerkTrajectory, takt.time_optimal_from and takt.solve.
void bind_any_state(pybind11::module_& m);

/// The result of `takt design` on a move design file, as takt.design returns it.
pybind11::object move_design_of(const std::string& path);

}  // namespace takt::python
