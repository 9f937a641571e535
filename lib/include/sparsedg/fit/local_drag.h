#pragma once
// A drag gesture as a local edit (fit/local_editor.h says what a local edit is): the studio's Drag
// tool, and every one-shot fit (LocalEditor::fit is a drag of two updates).
#include <memory>
#include <vector>

#include "sparsedg/core/edited_pose.h"
#include "sparsedg/core/mesh.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/fit/weight_fit.h"

namespace sdg {

// A drag gesture as a local edit: the pose before it, the centres (the handles, pins included)
// and the radius are fixed at the press; the targets move many times. The masked model, its
// WeightFit (the handles' adjoint solves) and the falloffs are made once; each update starts from
// the last one's change.
class LocalDrag {
public:
    // `holds`: vertices held where their targets are (pinned handles); they do not widen the
    // falloff (a pin inside it is held by its offset, spread inside the falloff only; one
    // outside it cannot move). ParameterError as LocalEditor::falloff, or for a pose of the wrong size.
    LocalDrag(const LocalEditor& editor, const EditedPose& before, const std::vector<int>& centres, double radius,
              const std::vector<int>& holds = {});
    ~LocalDrag();
    LocalDrag(LocalDrag&&) noexcept;
    LocalDrag& operator=(LocalDrag&&) noexcept;

    // One row per centre, then per hold, input units, reference placement (InputError for a wrong
    // row count or a non-finite target). `preview`: the pose from the plain solve (PoseModel::previewPose), for
    // the updates while the handle moves; the settled pose otherwise.
    LocalEditFit update(const Positions& targets, const WeightFitOptions& options, bool preview = false);
    // The release: the settled edit for these targets as if the gesture had gone there at once,
    // from no change (LocalEditor::fit's two updates, the same bits), so that where the drag ends
    // depends on where it was released, not on which of its moves were solved on the way (a busy
    // machine drops some) nor on the minimum the updates' path fell into.
    LocalEditFit settle(const Positions& targets, const WeightFitOptions& options);
    const std::vector<int>& centres() const;
    const std::vector<int>& holds() const;
    double radius() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
