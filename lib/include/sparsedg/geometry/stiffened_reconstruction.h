#pragma once
// The reconstruction of an edited pose, with its undeformed triangles made stiff.
//
// A blend of components is in general not the gradient field of any mesh (a joint bent by a
// linear blend of log rotations and stretches is not a bent joint), so the least-squares
// solve of pose_reconstructor.h leaves a residual, and it spreads evenly: into the undeformed
// body next to a bent leg, into both sides of a bent band. There it shows as a leak (a leg
// component that pulls the hip of the body by 1% of the diagonal on the planted creature).
//
// Here each triangle's term is weighted by 1 + s / (1 + |q|^2 / sigma^2): an undeformed triangle
// (q = 0) counts 1 + s times, a deformed one about once, so the residual stays where the edit
// deforms. A gradient field that is integrable is reproduced exactly at any s (it has no
// residual to move), so a real motion of a region (a leg that a component does rotate, by
// however little) is never held back. The weights depend on the pose, so each pose factors its
// own system (the ordering and pattern are computed once): about 10 ms for 22k triangles, where
// the plain solve takes 2 ms; PoseModel::previewPose keeps the plain solve for interaction.
#include <Eigen/Core>
#include <memory>

#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/core/mesh.h"

namespace sdg {

class PoseReconstructor;

class StiffenedReconstruction {
public:
    // Keeps a reference to `plain` (its operator, pinned vertices and components): keep it alive.
    explicit StiffenedReconstruction(const PoseReconstructor& plain);
    ~StiffenedReconstruction();
    StiffenedReconstruction(StiffenedReconstruction&&) noexcept;
    StiffenedReconstruction& operator=(StiffenedReconstruction&&) noexcept;

    // Positions for the gradients `gradients` of features `q` (one row of 9 per triangle), each
    // connected component on the reference's centroid like PoseReconstructor::fromGradients (the
    // caller places it). stiffness = s above (0: the plain solve's result), sigma in q's units.
    // Thread-safe (the factorisation is serialised).
    Positions solve(const Matrix3dList& gradients, const Eigen::Ref<const Features>& q, double stiffness,
                    double sigma, const Positions& centroidTarget) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
