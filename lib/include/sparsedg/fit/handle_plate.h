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
// Then kPlateRotationRounds rounds turn the blend's one-rings (geometry/cell_rotations.h): each
// vertex's best rotation of its one-ring from the blend to the pose, and the plate solved again
// for a pose whose Laplacian is the turned blend's (Sorkine et al.'s Laplacian editing with
// ARAP's rotations), the handles still exact. A carry that only translates shears a limb the
// handles swing; the turned one-rings swing with it. The rounds give up the bound above (a
// swung limb moves farther than its handle's offset). Measured in docs/quality.md ("The turned
// plate").
// The plate alone, before the rounds, measured on the marker measure (docs/quality.md, "Posing
// from markers": the thin plate over the surface): with 12 markers 0.59-0.89 times mesh IK's rms
// on four of the six sets in data/, the same on ict-facehead, 1.04 times on cloth-figure; with 4
// markers 0.79 times on the bundled example and within 2% of it on the other five.
#include <Eigen/Core>
#include <memory>

#include "sparsedg/core/progress.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/mesh_ik.h"

namespace sdg {

// The default rounds of one-ring rotations after the plate (0: the bounded plate alone).
inline constexpr int kPlateRotationRounds = 3;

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
    // `rotationRounds` >= 0 (ParameterError otherwise).
    HandleFit carry(const VertexTargets& targets, const HandleFit& fit, int rotationRounds = kPlateRotationRounds) const;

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

// HandlePlate(model).carry(targets, fit, rotationRounds).
HandleFit carryHandlesThinPlate(const PoseModel& model, const VertexTargets& targets, const HandleFit& fit,
                                 int rotationRounds = kPlateRotationRounds);

}  // namespace sdg
