// sparsedg.decompose: the core's decompose() with the settings of the settings table as
// keywords, checked before the input is read, the GIL released while it runs.
#include "decompose.h"

#include "progress_bridge.h"
#include "result.h"
#include "sequence.h"
#include "settings_keywords.h"
#include "sparsedg/pipeline/decompose.h"

namespace sdg::python {

namespace {

Result decomposeBinding(py::handle sequenceIn, const py::object& progress, const py::kwargs& keywords) {
    const DecompositionSettings settings = settingsFromKeywords(keywords, "decompose");
    checkSettings(settings);  // before a file is read: a bad combination fails at once
    const Sequence sequence = sequenceArgument(sequenceIn, progress);
    const MeshSequence input = sequence.toMeshSequence();
    return withProgress(progress, [&](const ProgressCallback& callback) { return Result(decompose(input, settings, callback)); });
}

}  // namespace

void bindDecompose(py::module_& m) {
    m.def("decompose", &decomposeBinding, py::arg("sequence"), py::kw_only(), py::arg("progress") = py::none(),
          R"doc(
decompose(sequence, *, progress=None, method="dg", K=50, dmin=0.1, dmax=0.7, ...) -> Result

Decomposes a Sequence (or the path or paths load_sequence takes) into K sparse localized
components, as `sparsedg decompose` does. Every setting of the settings table is a keyword
named as its CLI option (--dmin: dmin, --global-motion: global_motion, -K / --components: K or
components, lambda_ or lambda; the presets paper=True and compat=True), with the CLI's default;
settings_table() lists them. progress(stage, step, objective) is called as the work goes on;
returning False stops it (sparsedg.Cancelled), an exception it raises stops it and propagates;
Ctrl-C raises KeyboardInterrupt. The GIL is released while the core works. Bad settings
(check_settings) raise ValueError before the input is read.)doc");
}

}  // namespace sdg::python
