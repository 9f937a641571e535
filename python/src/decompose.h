#pragma once
// sparsedg.decompose (decompose.cpp): the core's decompose() with the settings table's keywords.
#include <pybind11/pybind11.h>

namespace sdg::python {

void bindDecompose(pybind11::module_& m);

}  // namespace sdg::python
