// The compiled part of the Python package `sparsedg` (python/sparsedg/__init__.py re-exports it):
// the core library's sequences, decompositions, poses, fits and evaluation on NumPy arrays.
#include <pybind11/pybind11.h>

#include "decompose.h"
#include "errors.h"
#include "evaluate.h"
#include "result.h"
#include "sequence.h"
#include "settings_keywords.h"

PYBIND11_MODULE(_sparsedg, m) {
    m.doc() = "SparseDG's core library (sparse localized deformation components) on NumPy arrays";
    sdg::python::registerErrors(m);
    sdg::python::bindSequence(m);
    sdg::python::bindResult(m);
    sdg::python::bindSettings(m);
    sdg::python::bindDecompose(m);
    sdg::python::bindEvaluate(m);
}
