#pragma once
// Local edits: a change of the component weights that is felt only near some vertices.
//
// A drag confined to the K weights cannot be local where the components are broad: every
// component that reaches the handle also reaches far from it, so meeting the handle deforms
// the mesh far away (docs/quality.md, "Local control"). A local edit fades the change out with
// the geodesic distance from its centres (the handles): element e of the pose gets the features
//     sum_k (w_k + sum_edits f_e dw_k) c_e^(k),
// f = smoothstep(1 - d_e / r) (1 at the centres, 0 from the radius r on, C1 in between), d_e the
// heat-method geodesic distance at rest (mean over a triangle's corners for deformation
// gradients). Beyond the radius nothing changes; inside it the pose is still a blend of the
// components (a partial rotation in the fading band for deformation gradients). It is soft
// selection, as in modelling tools, on the component space.
//
// The change is fitted like a drag (WeightFit, the stillness term and its relaxation) over the
// model whose components are the masked ones f c^(k) plus one fixed component, the pose before
// the edit; that model shares the factored reconstruction, so an edit costs a falloff (a few
// back-substitutions per centre), the handles' adjoint solves and the fit. A deformation-gradient
// blend restricted to a patch cannot always translate it (a rotated patch in a still
// surrounding mostly twists), and no component may move the handle at all (a body no component
// deforms): the offsets then take the handles the rest of the way. An offset is what is still
// missing at its handle (centre or pin inside the region), and the offsets are carried over the
// region the edit reaches (the vertices nearer the centres than the radius) like a thin plate
// with the region's border held still (geometry/region_carry.h, the bounded biharmonic carry on
// the clamped cotangent Laplacian at rest): every handle lands exactly, the field is smooth at
// the handles and fades out flat at the border (no tent, no crease), and its coefficients are
// >= 0 and sum to at most 1, so no vertex moves farther than the farthest handle's offset,
// however the handles' regions overlap. Each edit's
// shape (falloff, region, the carry's factorisation) is kept for the last few edits, so a pose
// is evaluated again with one blend of its handles' coordinates per edit.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/edited_pose.h"
#include "sparsedg/fit/handle_defaults.h"  // kDragFalloff
#include "sparsedg/fit/weight_fit.h"

namespace sdg {

class PoseModel;

struct LocalEditFit {
    LocalEdit edit;
    WeightFitResult fit;  // over the masked components (weights = edit.change)
    Positions pose;       // the pose with the edit, input units, reference placement (PoseModel::pose)
    // How much of the way the components took the centres: 1 - sum |offset at the centre| /
    // sum |target - position before| (1: the components alone; 0: the offsets did it all; NaN when
    // no centre was asked to move).
    double componentShare = 0;
};

class LocalEditor {
public:
    explicit LocalEditor(const PoseModel& model);  // keeps a reference: keep the model alive
    ~LocalEditor();
    LocalEditor(LocalEditor&&) noexcept;
    LocalEditor& operator=(LocalEditor&&) noexcept;

    // Makes now what every edit's falloff and carry need and keeps it (the geodesic distances'
    // factorisation at rest, the cotangent Laplacian), so that the first drag press does not wait
    // for them (on ict-facehead, 22,288 vertices, some 70 ms of a press). Thread-safe; optional.
    void prepare() const;

    // f per element (vertices for vertex SPLOCS, triangles for deformation gradients), from the
    // nearest centre. ParameterError for no centre, a centre out of range or a radius that is not > 0.
    Eigen::VectorXd falloff(const std::vector<int>& centres, double radius) const;
    // f_j per vertex for each centre j (V x centres): each centre's own falloff.
    Eigen::MatrixXd vertexFalloffs(const std::vector<int>& centres, double radius) const;
    // The pose's features (one row, the decomposition's feature units) and the pose itself
    // (input units, reference placement; previewPose: the plain solve, as PoseModel's).
    Eigen::RowVectorXd features(const EditedPose& pose) const;
    Positions pose(const EditedPose& pose) const;
    Positions previewPose(const EditedPose& pose) const;
    // Per vertex, how much of the edit's offsets reaches it: the sum of its carry's coefficients
    // (1 at a carried handle, 0 beyond the region, in [0, 1] between). ParameterError as falloff().
    Eigen::VectorXd carriedShare(const LocalEdit& edit) const;

    // The edit around the targets' vertices with `radius` that brings them to their targets
    // (input units, reference placement) from `before`, fitted with `options`
    // (handleFitOptions() for a drag; its anchor and bounds are ignored: the change starts at 0;
    // its mu is at least kLocalEditPull, fit/handle_defaults.h).
    // A target where its vertex already is (within 1e-9 of the diagonal) is a hold (a pin); the
    // others are the centres. The same as LocalDrag updates (fit/local_drag.h, which defines it).
    LocalEditFit fit(const VertexTargets& targets, const EditedPose& before, double radius,
                     const WeightFitOptions& options) const;

private:
    friend class LocalDrag;  // fit/local_drag.h
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
