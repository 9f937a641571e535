#pragma once
// sparsedg bench: the studio's drag tool on a decomposition (its press and its updates) and the
// cost of evaluating an edited pose (what the studio does on every slider move).
#include <Eigen/Core>

#include "bench/bench_measurement.h"

namespace sdg {
struct Decomposition;
class PoseModel;
}  // namespace sdg

namespace sdg::cli::bench {

// "drag press": a LocalDrag of one handle (the vertex the middle frame's pose moves most) at the
// default falloff, built from the weights w0 (the editor's geodesics already factored);
// "drag update": its updates with one Levenberg-Marquardt iteration and the preview pose, as the
// drag tool's; "edited pose, N local edits": LocalEditor::pose of a pose with 1 and 5 stored edits.
void benchDragRows(const RowInfo& info, const Decomposition& d, const PoseModel& model, const Eigen::VectorXd& w0, int repeats);

}  // namespace sdg::cli::bench
