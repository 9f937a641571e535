// sparsedg.evaluate: the core's evaluateHeldOut() as `sparsedg evaluate`, K and the method as
// lists, the other settings as decompose()'s keywords.
#include "evaluate.h"

#include <pybind11/stl.h>

#include "progress_bridge.h"
#include "sequence.h"
#include "settings_keywords.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/pipeline/held_out_evaluation.h"
#include "sparsedg/pipeline/held_out_markers.h"

namespace sdg::python {

namespace {

// A list of ints or names from one value or a sequence of them.
template <typename T>
std::vector<T> listArgument(const py::object& value) {
    if (py::isinstance<py::str>(value) || !py::isinstance<py::sequence>(value)) return {value.cast<T>()};
    return value.cast<std::vector<T>>();
}

py::list evaluateBinding(py::handle sequenceIn, int trainEvery, const py::object& components, const py::object& methods,
                         const py::object& fit, double fitPull, const py::object& markers, const py::object& markerVertices,
                         double markerFalloff, int markerFrames, const py::object& progress, const py::kwargs& keywords) {
    // As the CLI's evaluate: K and the method are lists here, the other settings are the base.
    EvaluationSettings settings;
    settings.trainEvery = trainEvery;
    if (trainEvery < 1) throw py::value_error("train_every must be at least 1, got " + std::to_string(trainEvery));
    settings.componentCounts = listArgument<int>(components);
    settings.methods.clear();
    for (const std::string& name : listArgument<std::string>(methods))
        settings.methods.push_back(parseEnum<Method>(name, "method"));
    if (settings.componentCounts.empty() || settings.methods.empty()) throw py::value_error("K and method need at least one value");
    settings.base = settingsFromKeywords(keywords, "evaluate", {"method", "components"});
    // The paper fits in feature space; an explicit fit wins.
    const auto given = [&](const char* name) { return keywords.contains(name) && PyObject_IsTrue(keywords[name].ptr()); };
    if (given("paper") || given("compat")) settings.fit = HeldOutFit::Features;
    if (!fit.is_none()) settings.fit = parseHeldOutFit(fit.cast<std::string>());
    settings.fitPull = fitPull;
    checkFitPull(fitPull);
    for (int K : settings.componentCounts) {
        DecompositionSettings check = settings.base;
        check.solver.components = K;
        checkSettings(check);  // the element count is checked per method later
    }
    // As evaluate --markers / --marker-file (pipeline/held_out_markers.h).
    if (!markers.is_none()) settings.markers.counts = listArgument<int>(markers);
    if (!markerVertices.is_none()) settings.markers.vertices = markerVertices.cast<std::vector<int>>();
    settings.markers.fit.falloff = markerFalloff;
    settings.markers.frames = markerFrames;
    if (settings.markers.enabled()) validate(settings.markers);
    const Sequence sequence = sequenceArgument(sequenceIn, progress);
    const MeshSequence input = sequence.toMeshSequence();
    const std::vector<EvaluationRow> rows = withProgress(
        progress, [&](const ProgressCallback& callback) { return evaluateHeldOut(input, settings, callback); });
    py::list out;
    for (const EvaluationRow& r : rows) {
        py::dict row;
        // The CLI's CSV columns.
        row["method"] = methodName(r.method);
        row["K"] = r.components;
        row["E_rms"] = r.erms;
        row["KG"] = r.kg;
        row["STED"] = r.sted;
        row["STED_s"] = r.stedSpatial;
        row["STED_t"] = r.stedTemporal;
        row["support"] = r.support;
        row["support_1pct"] = r.support1pct;
        row["moving_share"] = r.movingShare;
        row["dead"] = r.dead;
        row["seconds"] = r.seconds;
        row["lambda"] = r.lambda;
        py::list sequences;
        for (const SequenceErrors& e : r.sequences)
            sequences.append(py::dict(py::arg("name") = e.name, py::arg("test_frames") = e.frames, py::arg("E_rms") = e.erms,
                                      py::arg("KG") = e.kg, py::arg("STED") = e.sted, py::arg("STED_s") = e.stedSpatial,
                                      py::arg("STED_t") = e.stedTemporal));
        row["sequences"] = sequences;
        if (settings.markers.enabled()) {
            py::list markerRows;
            for (const MarkerFit& m : r.markers) {
                py::dict d;
                for (const auto& [name, value] : markerColumns(m)) d[py::str(name)] = value;
                d["markers"] = static_cast<int>(m.markers.size());
                d["marker_frames"] = static_cast<int>(m.frames.size());
                d["marker_vertices"] = m.markers;
                markerRows.append(d);
            }
            row["markers"] = markerRows;
        }
        out.append(row);
    }
    return out;
}

}  // namespace

void bindEvaluate(py::module_& m) {
    m.def("evaluate", &evaluateBinding, py::arg("sequence"), py::kw_only(), py::arg("train_every") = 10,
          py::arg("K") = std::vector<int>{5, 10, 20, 50}, py::arg("method") = std::vector<std::string>{"dg", "vertex"},
          py::arg("fit") = py::none(), py::arg("fit_pull") = kDefaultFitPull, py::arg("markers") = py::none(), py::arg("marker_vertices") = py::none(),
          py::arg("marker_falloff") = kDragFalloff, py::arg("marker_frames") = 10, py::arg("progress") = py::none(),
          R"doc(
The paper's held-out experiment, as `sparsedg evaluate`: trains on frames 0, n, 2n, ... (n =
train_every) of each sequence and fits the others, per method and K (each a value or a list).
fit: "vertex" or "features" (default vertex; features with paper or compat). fit_pull: the
vertex fit's pull towards the feature-space weights (evaluate --fit-pull; default 0). Other keywords
are the settings, as for decompose(). Returns one dict per row with the CLI's CSV columns
(method, K, E_rms, KG, STED, STED_s, STED_t, support, support_1pct, moving_share, dead,
seconds) and sequences (per sequence of a set: name, test_frames, E_rms, KG, STED, STED_s,
STED_t).
markers (a count or a list of counts; or marker_vertices, a list of vertex ids) also poses
marker_frames test frames (spread evenly; 0: all) from markers, as `evaluate --markers`: each row
then has markers, one dict per marker set with the CLI's CSV columns (markers, marker_frames,
rest_rms, arap_rms, weights_rms, edit_rms, fit_rms, ik_rms, floor_rms, ..._vertex, ..._handle and the same
with _worst) and marker_vertices; marker_falloff is the edit column's falloff (mesh IK's weights, then
a local edit: `fit --handles --falloff R`; default 0.2).)doc");
}

}  // namespace sdg::python
