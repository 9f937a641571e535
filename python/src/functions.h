#pragma once
// The module's functions that run the core's pipelines (decompose.cpp).
#include <pybind11/pybind11.h>

namespace sdg::python {

// decompose, evaluate, settings_table.
void bindFunctions(pybind11::module_& m);

}  // namespace sdg::python
