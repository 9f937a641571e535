#include "bench/drag_rows.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/fit/local_drag.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg::cli::bench {

void benchDragRows(const RowInfo& info, const Decomposition& d, const PoseModel& model, const Eigen::VectorXd& w0, int repeats) {
    const LocalEditor editor(model);
    const EditedPose before{w0, {}};
    RowInfo r = info;
    // What the studio makes when a result opens, on its worker (ResultBundle), before any press.
    r.stage = "drag preparation";
    r.notes = "LocalEditor::prepare, once per result: the geodesics' factorisation at rest and the cotangent Laplacian";
    printRow(r, measure(1, [&](int) { editor.prepare(); }));
    const Positions start = editor.pose(before);  // untimed
    const double diagonal = (start.colwise().maxCoeff() - start.colwise().minCoeff()).norm();
    const Positions goal = model.pose(d.solution.weights.row(d.frameCount() / 2).transpose());
    int handle = 0;
    (goal - start).rowwise().norm().maxCoeff(&handle);
    // As the studio's drag tool: one iteration per update, the preview pose, the stillness relaxed
    // from update to update.
    WeightFitOptions options = handleFitOptions();
    options.mu = 1e-8;
    options.maxIterations = 1;
    options.reachStages = 1;
    options.tolerance = 1e-9;
    options.rankOneUpdates = true;
    std::unique_ptr<LocalDrag> drag;
    r.stage = "drag press, 1 handle";
    r.notes = format("LocalDrag construction at falloff %.2g (the studio's press): the falloff, the masked model, its "
                     "WeightFit and the offsets' carry",
                     kDragFalloff);
    // Each press at another vertex (a new press builds its edit's region and carry).
    const int V = static_cast<int>(start.rows());
    printRow(r, measure(repeats, [&](int rep) {
        drag = std::make_unique<LocalDrag>(editor, before, std::vector<int>{static_cast<int>((handle + 7919LL * (rep + 1)) % V)}, kDragFalloff);
    }));
    drag = std::make_unique<LocalDrag>(editor, before, std::vector<int>{handle}, kDragFalloff);
    // A slow hand: 100 moves along the path (the studio solves one per mouse move it gets to).
    // Ten long moves hid that an update after a dropped relaxation formed an exact Jacobian.
    const int updates = std::max(repeats, 100);
    const Eigen::RowVector3d stepTo = (goal.row(handle) - start.row(handle)) / updates;
    Positions target = start.row(handle);
    LocalEditFit edit;
    edit.fit.stillness = options.stillness;
    r.stage = "drag update, 1 handle";
    const Timing t = measure(
        updates,
        [&](int) {
            options.stillness = edit.fit.stillness;
            edit = drag->update(target, options, true);
        },
        [&](int) { target += stepTo; });
    r.notes = format("%.0f updates towards the middle frame's place of the handle (%.1f%% of the diagonal): one iteration, "
                     "the preview pose; the handle ends %.1e of the diagonal off",
                     updates, 100 * (goal.row(handle) - start.row(handle)).norm() / diagonal,
                     (edit.pose.row(handle) - target).norm() / diagonal);
    printRow(r, t);
    // Stored edits: the last drag's, then four more at other vertices (fitted one after the other).
    EditedPose edited = before;
    edited.edits.push_back(edit.edit);
    for (int i = 1; i < 5; ++i) {
        const Positions now = editor.pose(edited);
        const int v = static_cast<int>((static_cast<long long>(i) * 7919 * 104729) % now.rows());
        VertexTargets targets;
        targets.vertices = {v};
        targets.positions = now.row(v) + Eigen::RowVector3d(0, 0.02 * diagonal, 0);
        edited.edits.push_back(editor.fit(targets, edited, kDragFalloff, handleFitOptions()).edit);
    }
    for (int edits : {1, 5}) {
        EditedPose p = before;
        p.edits.assign(edited.edits.begin(), edited.edits.begin() + edits);
        r.stage = "edited pose, " + std::to_string(edits) + " local edit" + (edits > 1 ? "s" : "");
        r.notes = "LocalEditor::pose (settled), as the studio after a slider move";
        printRow(r, measure(repeats, [&](int) { editor.pose(p); }, [&](int rep) { p.weights(rep % p.weights.size()) += 0.01; }));
        r.stage = "edited preview, " + std::to_string(edits) + " local edit" + (edits > 1 ? "s" : "");
        r.notes = "LocalEditor::previewPose (the plain solve), while a slider moves";
        printRow(r, measure(repeats, [&](int) { editor.previewPose(p); }, [&](int rep) { p.weights(rep % p.weights.size()) -= 0.01; }));
    }
}

}  // namespace sdg::cli::bench
