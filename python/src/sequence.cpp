#include "sequence.h"

#include <pybind11/stl.h>

#include "arrays.h"
#include "errors.h"
#include "paths.h"
#include "progress_bridge.h"
#include "sparsedg/io/make_sequence.h"
#include "sparsedg/io/training_set.h"

namespace sdg::python {

namespace {

std::string shapeOf(const py::array& a) { return py::str(py::tuple(a.attr("shape"))).cast<std::string>(); }

}  // namespace

Sequence::Sequence(py::handle framesIn, py::handle facesIn, std::vector<std::string> frameNames, double fps)
    : names(std::move(frameNames)), framesPerSecond(fps) {
    frames = float64Array(framesIn, "frames");
    if (frames.ndim() != 3 || frames.shape(2) != 3 || frames.shape(0) < 1 || frames.shape(1) < 3)
        throw py::value_error("frames must be F x V x 3 (F >= 1, V >= 3), got shape " + shapeOf(frames));
    faces = indexArray(facesIn, "faces", frames.shape(1));
    if (faces.ndim() != 2 || faces.shape(1) != 3 || faces.shape(0) < 1)
        throw py::value_error("faces must be M x 3 (M >= 1), got shape " + shapeOf(faces));
    if (names.empty())
        for (int f = 0; f < frameCount(); ++f) names.push_back("frame " + std::to_string(f));
    if (static_cast<int>(names.size()) != frameCount())
        throw py::value_error(std::to_string(names.size()) + " frame names for " + std::to_string(frameCount()) + " frames");
    if (!(fps >= 0) || !std::isfinite(fps)) throw py::value_error("fps must be >= 0 (0: not known)");
}

Sequence::Sequence(const MeshSequence& s) : names(s.frameNames), framesPerSecond(s.framesPerSecond), ranges(s.sequences) {
    const py::ssize_t F = s.frameCount(), V = s.vertexCount(), M = s.triangleCount();
    frames = py::array_t<double, py::array::c_style>({F, V, static_cast<py::ssize_t>(3)});
    double* out = frames.mutable_data();
    for (const Positions& x : s.frames) out = std::copy(x.data(), x.data() + x.size(), out);
    faces = py::array_t<int32_t, py::array::c_style>({M, static_cast<py::ssize_t>(3)});
    std::copy(s.faces.data(), s.faces.data() + s.faces.size(), faces.mutable_data());
}

MeshSequence Sequence::toMeshSequence() const {
    const int F = frameCount(), V = vertexCount();
    std::vector<Positions> x(F, Positions(V, 3));
    const double* in = frames.data();
    for (int f = 0; f < F; ++f, in += 3 * V) std::copy(in, in + 3 * V, x[f].data());
    Triangles t(faces.shape(0), 3);
    std::copy(faces.data(), faces.data() + faces.size(), t.data());
    MeshSequence s = makeSequence(std::move(t), std::move(x), names);
    s.framesPerSecond = framesPerSecond;
    s.sequences = ranges;
    return s;
}

namespace {

Sequence loadSequence(py::handle paths, const py::object& progress, double fps, const std::string& mesh,
                      const std::string& animation) {
    const std::vector<std::string> list = pathsArgument(paths, "load_sequence()");
    for (const std::string& p : list) requireExists(p);
    ImportOptions options;
    if (!(fps >= 0) || !std::isfinite(fps)) throw py::value_error("fps must be >= 0 (0: the file's own rate)");
    options.framesPerSecond = fps;
    options.mesh = mesh;
    options.animation = animation;
    const MeshSequence s = fileOperation([&] {
        return withProgress(progress, [&](const ProgressCallback& callback) { return loadTrainingSet(list, callback, options); });
    });
    return Sequence(s);
}

}  // namespace

Sequence sequenceArgument(py::handle value, const py::object& progress) {
    if (py::isinstance<Sequence>(value)) return value.cast<Sequence>();
    return loadSequence(value, progress, 0, {}, {});
}

void bindSequence(py::module_& m) {
    py::class_<Sequence>(m, "Sequence", R"doc(
A mesh animation: F frames of V vertices with one triangle list. Frame 0 is the reference.

Sequence(frames, faces, names=None, fps=0): frames F x V x 3 (float64), faces M x 3 (int32,
0-based). Arrays that are already C-contiguous float64 (frames) and int32 (faces) are kept as
they are, not copied: seq.frames is frames. They are checked (finite coordinates, a valid
reference mesh) when the sequence is made and again when a decomposition starts.)doc")
        .def(py::init([](py::handle frames, py::handle faces, py::object names, double fps) {
                 std::vector<std::string> n;
                 if (!names.is_none()) n = names.cast<std::vector<std::string>>();
                 Sequence s(frames, faces, std::move(n), fps);
                 s.toMeshSequence();  // the core's checks now, as ValueError
                 return s;
             }),
             py::arg("frames"), py::arg("faces"), py::arg("names") = py::none(), py::arg("fps") = 0.0)
        .def_readonly("frames", &Sequence::frames, "F x V x 3 float64 (the array given or read; not a copy)")
        .def_readonly("faces", &Sequence::faces, "M x 3 int32, 0-based")
        .def_readonly("names", &Sequence::names, "one name per frame (the file it came from)")
        .def_readonly("fps", &Sequence::framesPerSecond, "frames per second (0: not known)")
        .def_property_readonly(
            "sequences",
            [](const Sequence& s) {
                py::list out;
                for (const SequenceRange& r : s.ranges)
                    out.append(py::dict(py::arg("name") = r.name, py::arg("origin") = r.origin,
                                        py::arg("first_frame") = r.firstFrame, py::arg("frame_count") = r.frameCount));
                return out;
            },
            "the sequences of a training set read from several inputs (name, origin, first_frame, frame_count); "
            "empty for one")
        .def("__len__", &Sequence::frameCount)
        .def("__repr__", [](const Sequence& s) {
            return "<sparsedg.Sequence: " + std::to_string(s.frameCount()) + " frames, " + std::to_string(s.vertexCount()) +
                   " vertices, " + std::to_string(s.faces.shape(0)) + " triangles>";
        });

    m.def("load_sequence", &loadSequence, py::arg("path"), py::kw_only(), py::arg("progress") = py::none(),
          py::arg("fps") = 0.0, py::arg("mesh") = "", py::arg("animation") = "",
          R"doc(
Reads a mesh animation through the importer registry, as `sparsedg decompose` does: a folder of
OBJ/OFF/PLY frames (natural order), a reference SPLOCS .h5 animation, an FBX, glTF or Collada
scene; a list of paths is one training set (one connectivity, frame 0 of the first the
reference). fps samples a scene (0: the file's rate); mesh and animation choose in a scene with
several. OSError (FileNotFoundError) for a file that cannot be read, ValueError for bad options.)doc");
}

}  // namespace sdg::python
