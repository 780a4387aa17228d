#pragma once
// Shared by the module's binding files: JSON results as Python objects.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace takt::python {

/// nlohmann JSON → Python objects, through the json module: the same keys and values the command prints.
inline pybind11::object to_python(const nlohmann::ordered_json& j) {
  return pybind11::module_::import("json").attr("loads")(j.dump());
}

/// Binds takt.Move, takt.move and the move design (python/move_bindings.cpp).
void bind_moves(pybind11::module_& m);

/// The result of `takt design` on a move design file, as takt.design returns it.
pybind11::object move_design_of(const std::string& path);

}  // namespace takt::python
