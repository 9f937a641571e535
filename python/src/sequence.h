#pragma once
// sparsedg.Sequence: a mesh animation as NumPy arrays (frames F x V x 3 float64, faces M x 3
// int32, C-contiguous), kept as given when they already are such arrays (no copy), with frame
// names, a frame rate and, for a training set of several inputs, each sequence's range. It
// becomes the core's MeshSequence (makeSequence: the checks of every input) when work starts.
// load_sequence reads one or several inputs through the importer registry (io/importer.h), as
// the CLI's decompose and evaluate do (loadTrainingSet).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg::python {

namespace py = pybind11;

struct Sequence {
    py::array_t<double, py::array::c_style> frames;  // F x V x 3
    py::array_t<int32_t, py::array::c_style> faces;  // M x 3
    std::vector<std::string> names;                  // one per frame
    double framesPerSecond = 0;                      // 0: not known
    std::vector<SequenceRange> ranges;               // several sequences as one set; empty: one

    // Checks the arrays' shapes (ValueError); names empty: "frame 0", "frame 1", ...
    Sequence(py::handle frames, py::handle faces, std::vector<std::string> names, double framesPerSecond);
    explicit Sequence(const MeshSequence& sequence);

    int frameCount() const { return static_cast<int>(frames.shape(0)); }
    int vertexCount() const { return static_cast<int>(frames.shape(1)); }
    // The core's sequence (a copy of the arrays), checked as every input is (InputError). Needs the GIL.
    MeshSequence toMeshSequence() const;
};

// A Sequence, or a path or list of paths for load_sequence (a str or os.PathLike).
Sequence sequenceArgument(py::handle value, const py::object& progress);

void bindSequence(py::module_& m);

}  // namespace sdg::python
