#include "result.h"

#include <limits>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <map>
#include <string>

#include "arrays.h"
#include "errors.h"
#include "paths.h"
#include "progress_bridge.h"
#include "settings_keywords.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/blend_shape_animation.h"
#include "sparsedg/fit/frame_fit.h"
#include "sparsedg/pose/frame_reproduction.h"
#include "sparsedg/fit/handle_edit.h"
#include "sparsedg/fit/handle_plate.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/fit/mesh_ik.h"
#include "sparsedg/decompose/settings_schema.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/pipeline/decompose.h"

namespace sdg::python {

Result::Result(Decomposition decomposition) : decomposition_(std::make_unique<Decomposition>(std::move(decomposition))) {}

namespace {

constexpr py::ssize_t kDouble = sizeof(double);

const Decomposition& of(const py::object& self) { return self.cast<const Result&>().decomposition(); }

// Frame f's weights, or ValueError naming `what` as the CLI's --frame does.
Eigen::VectorXd frameWeights(const Decomposition& d, int f, const char* what) {
    if (f < 0 || f >= d.frameCount())
        throw py::value_error(std::string(what) + " " + std::to_string(f) + " is out of range (0.." +
                              std::to_string(d.frameCount() - 1) + ")");
    return d.solution.weights.row(f).transpose();
}

// The CLI's startWeights: all 0, or frame F's; then `weights` applied, a dict {k: w} onto them or
// an array of K that replaces them (then no frame).
Eigen::VectorXd startWeights(const Decomposition& d, const py::object& weights, const py::object& frame) {
    const int K = d.componentCount();
    Eigen::VectorXd w = Eigen::VectorXd::Zero(K);
    if (!frame.is_none()) w = frameWeights(d, frame.cast<int>(), "frame");
    if (weights.is_none()) return w;
    if (py::isinstance<py::dict>(weights)) {
        for (const auto& item : weights.cast<py::dict>()) {
            if (!PyIndex_Check(item.first.ptr()) || py::isinstance<py::bool_>(item.first))
                throw py::value_error("weights: a component is a whole number, got " + py::repr(item.first).cast<std::string>());
            const long long k = item.first.cast<long long>();
            if (k < 0 || k >= K)
                throw py::value_error("weights: component " + std::to_string(k) + " does not exist (0.." + std::to_string(K - 1) + ")");
            const double v = item.second.cast<double>();
            if (!std::isfinite(v)) throw py::value_error("weights: component " + std::to_string(k) + " has a weight that is not finite");
            w(static_cast<int>(k)) = v;
        }
        return w;
    }
    if (!frame.is_none())
        throw py::value_error("weights as an array replace frame's weights: give a dict {component: weight} to change some");
    return vectorFrom(weights, "weights", K);
}

py::array_t<double> pose(const Result& r, const Eigen::VectorXd& w) {
    Positions x;
    {
        py::gil_scoped_release release;
        x = r.withModel([&](const PoseModel& model) { return model.pose(w); });
    }
    return positionsArray(x);
}

py::object namespaceOf(py::dict values) { return py::module_::import("types").attr("SimpleNamespace")(**values); }

// Handles as the CLI's handles file holds them: {vertex: (x, y, z)} or (vertices, positions).
VertexTargets handlesArgument(const py::object& handles, int V) {
    VertexTargets t;
    std::vector<int> vertices;
    Positions positions;
    if (py::isinstance<py::dict>(handles)) {
        const py::dict d = handles.cast<py::dict>();
        positions.resize(static_cast<Eigen::Index>(d.size()), 3);
        int i = 0;
        for (const auto& item : d) {
            if (!PyIndex_Check(item.first.ptr())) throw py::value_error("handles: a vertex is a whole number, got " + py::repr(item.first).cast<std::string>());
            vertices.push_back(item.first.cast<int>());
            positions.row(i++) = positionsFrom(py::make_tuple(item.second), "handles: the position of vertex " + std::to_string(vertices.back()), 1);
        }
    } else if (py::isinstance<py::tuple>(handles) && py::len(handles) == 2) {
        const py::tuple pair = handles.cast<py::tuple>();
        const py::array_t<int32_t, py::array::c_style> v = indexArray(pair[0], "handles: the vertices", V);
        if (v.ndim() != 1) throw py::value_error("handles: the vertices must be a 1-D array");
        vertices.assign(v.data(), v.data() + v.size());
        positions = positionsFrom(pair[1], "handles: the positions", v.size());
    } else {
        throw py::value_error("handles must be a dict {vertex: (x, y, z)} or a pair (vertices, positions)");
    }
    if (vertices.empty()) throw py::value_error("handles: no handles");
    t.vertices = vertices;
    t.positions = positions;
    return t;
}

py::object fit(const py::object& self, const py::object& handles, const py::object& target, const py::object& weights,
               const py::object& frame, double mu, const py::object& stillness, const py::object& falloffArgument) {
    const Result& r = self.cast<const Result&>();
    const Decomposition& d = r.decomposition();
    const int V = static_cast<int>(d.reference.rows());
    if (handles.is_none() == target.is_none()) throw py::value_error("give either handles=... or target=...");
    if (!(mu >= 0) || !std::isfinite(mu)) throw py::value_error("mu must be >= 0");
    if (!stillness.is_none() && handles.is_none()) throw py::value_error("stillness goes with handles=");
    if (!falloffArgument.is_none() && handles.is_none()) throw py::value_error("falloff goes with handles=");
    // No falloff: mesh IK's weights and a thin plate over the surface, as `fit --handles` without
    // --falloff (fit/handle_plate.h).
    const bool meshIk = !handles.is_none() && falloffArgument.is_none();
    // "auto": the data's reach (fit/data_reach.h), as `fit --falloff auto`.
    const bool fromData = py::isinstance<py::str>(falloffArgument) && falloffArgument.cast<std::string>() == "auto";
    if (py::isinstance<py::str>(falloffArgument) && !fromData) throw py::value_error("falloff must be a number or 'auto'");
    const double falloff = falloffArgument.is_none() ? 0.0 : fromData ? kDataFalloff : falloffArgument.cast<double>();
    if (!fromData && (!(falloff >= 0) || !std::isfinite(falloff))) throw py::value_error("falloff must be finite and >= 0, or 'auto'");
    const bool local = falloff > 0 || fromData;
    // falloff > 0 starts from mesh IK's weights: only the weights alone (falloff=0) use these.
    if ((meshIk || local) && (!stillness.is_none() || mu != 0))
        throw py::value_error("stillness and mu go with falloff=0, the weights alone (mesh IK, the default for handles and the "
                              "start of falloff > 0, has a prior of its own)");
    WeightFitOptions options;
    options.mu = mu;
    const bool startGiven = !weights.is_none() || !frame.is_none();
    const Eigen::VectorXd w = startWeights(d, weights, frame);
    py::dict out;
    if (!target.is_none()) {
        const Positions x = positionsFrom(target, "target", V);
        FrameFit f;
        {
            py::gil_scoped_release release;
            f = r.withModel([&](const PoseModel& model) { return fitFrame(model, x, startGiven ? &w : nullptr, options); });
        }
        out["weights"] = vectorArray(f.fit.weights);
        out["pose"] = positionsArray(f.pose);
        out["start"] = vectorArray(f.start);
        out["erms"] = f.erms;
        out["start_erms"] = f.startErms;
        out["objective"] = f.fit.objective;
        out["start_objective"] = f.fit.startObjective;
        out["iterations"] = f.fit.iterations;
        return namespaceOf(out);
    }
    // Handles: what `sparsedg fit --handles` uses (the mesh away from the handles kept in shape).
    options = handleFitOptions();
    options.mu = mu;
    if (!stillness.is_none()) {
        options.stillness = stillness.cast<double>();
        if (!(options.stillness >= 0) || !std::isfinite(options.stillness)) throw py::value_error("stillness must be finite and >= 0");
    }
    const VertexTargets t = handlesArgument(handles, V);
    HandleFit h;
    {
        py::gil_scoped_release release;
        h = r.withPlate([&](const PoseModel& model, const HandlePlate& plate) {
            if (meshIk) return fitHandlesThinPlate(model, t, MeshIkOptions{}, startGiven ? &w : nullptr, {}, &plate);
            if (local) return fitHandlesLocally(model, t, falloff, MeshIkOptions{}, startGiven ? &w : nullptr);
            WeightFit fit(model);
            return fitHandles(model, fit, t, w, options);
        });
    }
    // The worst handle as the CLI prints it (HandleFit, fit/handle_fit.h).
    out["weights"] = vectorArray(h.fit.weights);
    out["pose"] = positionsArray(h.pose);
    out["start"] = vectorArray(w);
    out["worst_distance"] = h.worstDistance;
    out["worst_vertex"] = h.worstVertex;
    out["worst_share"] = h.worstShare;
    // falloff > 0: the radius the rest was carried over (the data's with 'auto').
    out["falloff"] = local ? h.falloff : 0.0;
    out["objective"] = h.fit.objective;
    out["start_objective"] = h.fit.startObjective;
    out["iterations"] = h.fit.iterations;
    return namespaceOf(out);
}

py::object blendShapes(const Result& r, double fps) {
    if (!(fps > 0) || !std::isfinite(fps)) throw py::value_error("fps must be > 0");
    BlendShapeAnimation a;
    {
        py::gil_scoped_release release;
        a = r.withModel([&](const PoseModel& model) { return componentBlendShapes(model, fps); });
    }
    const py::ssize_t T = a.targetCount(), V = a.rest.rows(), F = a.frameCount();
    py::array_t<double> deltas({T, V, static_cast<py::ssize_t>(3)});
    py::list names, negativeOf;
    for (py::ssize_t t = 0; t < T; ++t) {
        const Positions& delta = a.targets[t].delta;
        std::copy(delta.data(), delta.data() + delta.size(), deltas.mutable_data() + t * V * 3);
        names.append(a.targets[t].name);
        negativeOf.append(a.targets[t].negativeOf);
    }
    py::array_t<double> weights({F, T});
    for (py::ssize_t f = 0; f < F; ++f)
        for (py::ssize_t t = 0; t < T; ++t) weights.mutable_at(f, t) = a.weights(f, t);
    py::dict out;
    out["rest"] = positionsArray(a.rest);
    out["names"] = names;
    out["deltas"] = deltas;
    out["negative_of"] = negativeOf;
    out["weights"] = weights;
    out["linearisation_erms"] = a.linearisationErms;
    out["exact"] = a.exact;
    return namespaceOf(out);
}

Result loadResult(py::handle path) {
    const std::string p = pathArgument(path, "load_result()");
    requireExists(p);
    return fileOperation([&] {
        py::gil_scoped_release release;
        return Result(loadDecomposition(p));
    });
}

}  // namespace

void bindResult(py::module_& m) {
    py::class_<Result>(m, "Result", R"doc(
A decomposition: what `sparsedg decompose` saves (README, "The result file"). Made by
decompose() or load_result(). Its arrays are read-only views of the result, not copies.)doc")
        .def_property_readonly("method", [](const py::object& self) { return std::string(methodName(of(self).method())); },
                               "'dg' (deformation gradients) or 'vertex' (vertex SPLOCS)")
        .def_property_readonly("K", [](const py::object& self) { return of(self).componentCount(); }, "the number of components")
        .def_property_readonly(
            "weights",
            [](const py::object& self) {
                const Eigen::MatrixXd& W = of(self).solution.weights;  // column-major F x K
                return readOnlyView(W.data(), {W.rows(), W.cols()}, {kDouble, kDouble * W.rows()}, self);
            },
            "F x K float64, the weight of each component in each frame (a read-only view)")
        .def_property_readonly(
            "components",
            [](const py::object& self) {
                const Decomposition& d = of(self);
                const Eigen::MatrixXd& C = d.solution.components;  // column-major K x (b E)
                const py::ssize_t K = C.rows(), b = d.blockSize(), E = d.elementCount();
                return readOnlyView(C.data(), {K, E, b}, {kDouble, kDouble * K * b, kDouble * K}, self);
            },
            "K x E x b float64 (a read-only view): vertex: E = V vertices, b = 3, displacements in normalised units; "
            "dg: E = M triangles, b = 9, q = [u; p] (rotation vector, stretch)")
        .def_property_readonly(
            "objectives",
            [](const py::object& self) {
                const std::vector<double>& e = of(self).solution.objective;
                return readOnlyView(e.data(), {static_cast<py::ssize_t>(e.size())}, {kDouble}, self);
            },
            "the objective after each outer iteration, as the CLI prints it (iteration NNN, E=...); a read-only view")
        .def_property_readonly("settings", [](const py::object& self) { return settingsDict(of(self).settings); },
                               "the settings, keyword -> value (the keywords decompose() takes)")
        .def_property_readonly(
            "faces",
            [](const py::object& self) {
                const Triangles& t = of(self).faces;
                return readOnlyView(t.data(), {t.rows(), static_cast<py::ssize_t>(3)}, {3 * py::ssize_t(sizeof(int)), py::ssize_t(sizeof(int))}, self);
            },
            "M x 3 int32, 0-based (a read-only view)")
        .def_property_readonly(
            "reference",
            [](const py::object& self) {
                const Decomposition& d = of(self);
                return positionsArray(d.normalization.toInput(d.reference));
            },
            "V x 3, frame 0 as decomposed (aligned), in input units (a new array)")
        .def_property_readonly("frame_names", [](const py::object& self) { return of(self).frameNames; })
        .def_property_readonly(
            "sequences",
            [](const py::object& self) {
                py::list out;
                for (const SequenceRange& r : of(self).sequences)
                    out.append(py::dict(py::arg("name") = r.name, py::arg("origin") = r.origin,
                                        py::arg("first_frame") = r.firstFrame, py::arg("frame_count") = r.frameCount));
                return out;
            },
            "the sequences trained on as one set (empty: one)")
        .def_property_readonly(
            "support",
            [](const py::object& self) {
                const Decomposition& d = of(self);
                Eigen::VectorXd s(d.componentCount());
                for (int k = 0; k < d.componentCount(); ++k) s(k) = d.supportShare(k);
                return vectorArray(s);
            },
            "per component, the share of elements where it is not zero")
        .def_property_readonly(
            "lambda_choice",
            [](const py::object& self) -> py::object {
                const LambdaChoiceReport& c = of(self).lambdaChoice;
                if (c.empty()) return py::none();
                py::list candidates;
                for (const LambdaCandidate& k : c.candidates)
                    candidates.append(py::dict(py::arg("lambda") = k.lambda, py::arg("validation_erms") = k.validationErms,
                                               py::arg("moving_share") = k.movingShare,
                                               py::arg("dead_components") = k.deadComponents));
                return py::dict(py::arg("chosen") = c.chosenLambda(), py::arg("candidates") = candidates,
                                py::arg("training_frames") = c.trainingFrames,
                                py::arg("validation_frames") = c.validationFrames);
            },
            "how lambda was chosen with lambda_=\"auto\" (chosen, candidates with their validation E_rms, "
            "moving share and dead components, the inner training and validation frame counts); None when it was given")
        .def_property_readonly(
            "noise_level",
            [](const py::object& self) -> py::object {
                const NoiseLevel& n = of(self).noiseLevel;
                if (!n.measured()) return py::none();
                return py::dict(py::arg("jitter") = n.medianNoise, py::arg("motion") = n.medianMotion,
                                py::arg("ratio") = n.medianRatio, py::arg("noisy") = n.noisy);
            },
            "the training frames' vertex noise level: median jitter and motion (input units), their ratio "
            "and whether that is noisy as captures can be (ratio above 1%, where the 1% locality measures "
            "count noise); None when not measured (a file written before it was kept)")
        .def_property_readonly("centres", [](const py::object& self) { return of(self).solution.centres; },
                               "per component, its support centre (element index)")
        .def_property_readonly("data_scale", [](const py::object& self) { return of(self).solution.dataScale; },
                               "the solver's 1/std(X)")
        .def(
            "reconstruct",
            [](const py::object& self, const py::object& weights, const py::object& frame) {
                const Result& r = self.cast<const Result&>();
                return pose(r, startWeights(r.decomposition(), weights, frame));
            },
            py::arg("weights") = py::none(), py::arg("frame") = py::none(),
            R"doc(
The pose of K weights, V x 3 in input units and the reference placement: the settled pose,
what `sparsedg reconstruct` writes. weights: an array of K, or a dict {component: weight}
applied onto all 0 or onto frame's weights (as --frame F --weights 0=0.8,3=-0.5).)doc")
        .def(
            "reproduce_frame",
            [](const py::object& self, int f) {
                const Result& r = self.cast<const Result&>();
                frameWeights(r.decomposition(), f, "frame");
                Positions x;
                {
                    py::gil_scoped_release release;
                    x = r.withModel([&](const PoseModel& model) { return reproduceFrame(model, f); });
                }
                return positionsArray(x);
            },
            py::arg("frame"),
            "Frame f from its own weights by the frame rule (input units and placement): what `sparsedg export "
            "--animation` writes")
        .def("fit", &fit, py::kw_only(), py::arg("handles") = py::none(), py::arg("target") = py::none(),
             py::arg("weights") = py::none(), py::arg("frame") = py::none(), py::arg("mu") = 0.0,
             py::arg("stillness") = py::none(), py::arg("falloff") = py::none(),
             R"doc(
The weights whose pose best matches vertex targets, fitted in vertex space, as `sparsedg fit`:
target=V x 3 (an unseen frame, input units; its rigid motion removed as decompose removed it)
or handles={vertex: (x, y, z)} / (vertices, positions) (input units, reference placement).
The start: weights / frame as for reconstruct(), else the feature-space fit (target) or all 0
(handles); mu pulls towards it (target, or handles with falloff=0); stillness (handles with
falloff=0, default 10 as `fit --stillness`) keeps the mesh away from the handles in shape;
handles without falloff are as `fit --handles`: mesh IK's weights (from the components and a
prior from the training weights), the rest carried like a thin plate over the whole surface (the
handles met exactly); falloff
(handles only, as `fit --falloff`: a share of the diagonal, or 'auto' for the data's reach of the
moving handles) takes mesh IK's fit and carries what its blend leaves like a thin plate over the
surface within that geodesic distance of the handles, fading into the default's thin plate
(beyond it the pose is that plate before its rotation rounds); 0 fits the weights alone (no mesh
IK).
Returns a namespace: weights, pose (V x 3, input units), start, objective, start_objective,
iterations, and erms, start_erms (target: E_rms x1000 in normalised units, evaluate's measure)
or worst_distance, worst_vertex, worst_share and falloff (the carry's radius, 0 without; handles).)doc")
        .def("blend_shapes", &blendShapes, py::arg("fps") = kDefaultFramesPerSecond,
             R"doc(
The components as blend shapes, as `sparsedg export --components` writes them: rest (V x 3),
names, deltas (T x V x 3, input units), negative_of (per target, the target it negates or -1),
weights (F x T, all >= 0), linearisation_erms, exact.)doc")
        .def(
            "save",
            [](const py::object& self, py::handle path) {
                const Result& r = self.cast<const Result&>();
                const std::string p = pathArgument(path, "save()");
                fileOperation([&] {
                    py::gil_scoped_release release;
                    saveDecomposition(p, r.decomposition());
                    return 0;
                });
            },
            py::arg("path"), "Saves the result file (HDF5, written to a temporary sibling and renamed: never half-written)")
        .def("__repr__", [](const py::object& self) {
            const Decomposition& d = of(self);
            return "<sparsedg.Result: " + std::string(methodName(d.method())) + ", K = " + std::to_string(d.componentCount()) +
                   ", " + std::to_string(d.frameCount()) + " frames, " + std::to_string(d.reference.rows()) + " vertices>";
        });

    m.def("load_result", &loadResult, py::arg("path"),
          "Reads a result file (HDF5, README \"The result file\"); OSError (FileNotFoundError) if it cannot be read");
}

}  // namespace sdg::python
