#pragma once
// sparsedg.evaluate (evaluate.cpp): the core's held-out experiment, as `sparsedg evaluate`.
#include <pybind11/pybind11.h>

namespace sdg::python {

void bindEvaluate(pybind11::module_& m);

}  // namespace sdg::python
