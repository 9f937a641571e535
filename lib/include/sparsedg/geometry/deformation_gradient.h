#pragma once
// Per-triangle deformation gradients and their 9-number features q = [u; p] (docs/method.md section 4).
#include <Eigen/Core>
#include <Eigen/StdVector>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// One row per triangle: q = [u1 u2 u3 p1..p6], p = (a-1, b-1, c-1, d, e, f) for
// P = [[a,d,e],[d,b,f],[e,f,c]].
using Features = Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor>;
using Matrix3dList = std::vector<Eigen::Matrix3d, Eigen::aligned_allocator<Eigen::Matrix3d>>;

// How the stretch P enters the features: the paper's p = g(P - I), or g(log P). The log keeps a
// few extremely stretched triangles from dominating X (a 22x stretch is 21 linearly, 3.1 as a log)
// and makes blending multiplicative; both map the reference (P = I) to 0.
enum class StretchRepresentation { Linear, Log };

struct PolarDecomposition {
    Eigen::Matrix3d rotation;  // U, always a proper rotation
    Eigen::Matrix3d stretch;   // P = S + n n^T (symmetric)
};

// J = U S by SVD with the determinant fix; P = S + n n^T for the reference unit normal n.
PolarDecomposition polarDecomposition(const Eigen::Matrix3d& gradient, const Eigen::Vector3d& normal);

Eigen::Matrix<double, 6, 1> stretchVector(const Eigen::Matrix3d& stretch);
Eigen::Matrix3d stretchMatrix(const Eigen::Matrix<double, 6, 1>& p);
// The 6 stretch features of P in the chosen representation, and back.
Eigen::Matrix<double, 6, 1> encodeStretch(const Eigen::Matrix3d& stretch, StretchRepresentation representation);
Eigen::Matrix3d decodeStretch(const Eigen::Matrix<double, 6, 1>& p, StretchRepresentation representation);
// J = exp(u) P(p) of one triangle's 9 features q = [u; p].
Eigen::Matrix3d gradientFromFeature(const Eigen::Matrix<double, 1, 9>& q, StretchRepresentation representation);

// Precomputes, for the reference mesh, the map from deformed edges to the minimum-norm
// gradient J = V' R^-1 Q2^T, and the reference normals.
class DeformationGradients {
public:
    DeformationGradients(const Positions& reference, const Triangles& faces);

    int triangleCount() const { return static_cast<int>(normals_.size()); }
    const Eigen::Vector3d& normal(int triangle) const { return normals_[triangle]; }
    // R^-1 Q2^T of the reference edges: J = V' * pseudoInverse for deformed edges V'.
    const Eigen::Matrix<double, 2, 3>& pseudoInverse(int triangle) const { return pseudoInverse_[triangle]; }
    const Triangles& faces() const { return faces_; }

    Eigen::Matrix3d gradient(int triangle, const Positions& frame) const;
    Matrix3dList gradients(const Positions& frame) const;
    // Features of a frame w.r.t. the reference (parallel over triangles).
    Features features(const Positions& frame, StretchRepresentation stretch = StretchRepresentation::Linear) const;
    // The inverse map q -> J = exp(u) P(p) (parallel over triangles).
    // (Ref: a Features matrix, or a map over contiguous rows of 9, without a copy.)
    Matrix3dList gradientsFromFeatures(const Eigen::Ref<const Features>& q,
                                       StretchRepresentation stretch = StretchRepresentation::Linear) const;
    // The same for the listed triangles only, into `gradients` (parallel over the list).
    void updateGradientsFromFeatures(const Eigen::Ref<const Features>& q, const std::vector<int>& triangles,
                                     StretchRepresentation stretch, Matrix3dList& gradients) const;

private:
    Triangles faces_;
    int vertexCount_ = 0;
    std::vector<Eigen::Matrix<double, 2, 3>, Eigen::aligned_allocator<Eigen::Matrix<double, 2, 3>>> pseudoInverse_;  // R^-1 Q2^T
    std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>> normals_;
    // Orthonormal reference tangent basis [t1 t2] with t1 x t2 = n (closed-form polar in features()).
    std::vector<Eigen::Matrix<double, 3, 2>, Eigen::aligned_allocator<Eigen::Matrix<double, 3, 2>>> tangents_;
};

}  // namespace sdg
