#pragma once
// Vertex positions from per-triangle deformation gradients (METHOD.md section 7):
// min_x sum_f A_f ||grad_f x - J_f||_F^2, the normal matrix is the positive cotan Laplacian,
// one vertex per connected component is fixed; factored once, one solve per pose.
#include <Eigen/Core>
#include <memory>

#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/core/mesh.h"

namespace sdg {

class PoseReconstructor {
public:
    PoseReconstructor(const Positions& reference, const Triangles& faces);
    ~PoseReconstructor();
    PoseReconstructor(PoseReconstructor&&) noexcept;
    PoseReconstructor& operator=(PoseReconstructor&&) noexcept;

    // Positions whose gradients best fit `gradients`; each connected component is translated
    // so that its centroid equals that of `centroidTarget`'s same component (pass the reference
    // for new poses, the original frame when reproducing a frame).
    Positions fromGradients(const Matrix3dList& gradients, const Positions& centroidTarget) const;
    Positions fromFeatures(const Features& q, const Positions& centroidTarget,
                           StretchRepresentation stretch = StretchRepresentation::Linear) const;

    const DeformationGradients& gradientOperator() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
