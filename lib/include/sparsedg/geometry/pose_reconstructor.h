#pragma once
// Vertex positions from per-triangle deformation gradients (docs/method.md section 7):
// min_x sum_f A_f ||grad_f x - J_f||_F^2, the normal matrix is the positive cotan Laplacian,
// one vertex per connected component is fixed; factored once, one solve per pose.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/element_adjacency.h"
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

    // The linear map behind fromGradients, for derivatives of poses (WeightFit).
    int vertexCount() const;
    // Row k = A_f grad(phi_k)^T: corner k of face f receives J_f times row k, transposed.
    const Eigen::Matrix3d& weightedGradient(int face) const;
    double area(int face) const;  // of the reference triangle
    const VertexCorners& vertexCorners() const;  // the triangle corners at each vertex
    const std::vector<int>& vertexComponentIds() const;  // connected component of every vertex
    int componentCount() const;
    bool pinned(int vertex) const;  // one pinned vertex per component (its position is 0 before the placement)
    // Solves the factored system for the columns of `rhs` (V x m, one row per vertex) in place;
    // pinned rows are zeroed first, so that the result is that of the unpinned rows alone. The
    // system is symmetric: the same call serves adjoint solves.
    void solveLaplacian(Eigen::MatrixXd& rhs) const;
    // Translates each connected component of `pose` so that its centroid is that of the same
    // component of `centroidTarget`: the placement fromGradients ends with.
    void centreOnTarget(Positions& pose, const Positions& centroidTarget) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
