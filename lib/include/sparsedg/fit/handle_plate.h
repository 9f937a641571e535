#pragma once
// `sparsedg fit --handles`' default (Python's fit(handles=), evaluate --markers' `fit` column):
// mesh IK's weights (fit/mesh_ik.h: the blend that reaches the handles as far as the components
// allow, under the training frames' prior), their blend laid on the handles by its best rigid
// motion (three or more handles off one line; a translation-free lay otherwise), and what that
// blend still leaves at the handles carried over the whole surface like a thin plate: the bounded
// biharmonic carry (geometry/region_carry.h) over every mesh piece that holds a handle, with no
// border. The handles land exactly; the field is smooth at the handles (mesh IK's own pose
// carries the same misfit harmonically, a membrane pointed at each handle) and its coefficients
// are >= 0 and sum to 1, so no vertex moves off the blend farther than the farthest handle's
// offset. Pieces without a handle keep mesh IK's pose.
// Measured on the marker measure (docs/quality.md, "Posing from markers": the thin plate over the
// surface): with 12 markers 0.59-0.89 times mesh IK's rms on four of the six sets in data/, the
// same on ict-facehead, 1.04 times on cloth-figure; with 4 markers 0.79 times on the bundled
// example and within 2% of it on the other five.
#include <Eigen/Core>
#include <memory>

#include "sparsedg/core/progress.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/mesh_ik.h"

namespace sdg {

// The carry of one handle set, kept: its factorisation over the surface depends on the mesh and
// the handle vertices only, so fits whose handles move but stay on the same vertices (the Blender
// add-on's empties while one is dragged, Python's Result.fit) pay one back-substitution each.
class HandlePlate {
public:
    explicit HandlePlate(const PoseModel& model);  // keeps a reference: keep the model alive
    ~HandlePlate();
    HandlePlate(HandlePlate&&) noexcept;
    HandlePlate& operator=(HandlePlate&&) noexcept;
    // `fit`'s weights held (mesh IK's, or any handle fit's), their blend laid on the handles and
    // the rest carried as above; the pose of pieces without a handle is `fit`'s. Thread-safe.
    HandleFit carry(const VertexTargets& targets, const HandleFit& fit) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// targets.normalised must be false. `start` (optional) is mesh IK's one start; `progress` as
// MeshIk::solve's; `plate` (optional) a kept carry of `model` (a new one without). The result's
// weights are mesh IK's; weightsWorstShare is their blend's worst handle (before the carry).
HandleFit fitHandlesThinPlate(const PoseModel& model, const VertexTargets& targets, const MeshIkOptions& ik = {},
                              const Eigen::VectorXd* start = nullptr, const ProgressCallback& progress = {},
                              const HandlePlate* plate = nullptr);

// HandlePlate(model).carry(targets, fit).
HandleFit carryHandlesThinPlate(const PoseModel& model, const VertexTargets& targets, const HandleFit& fit);

}  // namespace sdg
