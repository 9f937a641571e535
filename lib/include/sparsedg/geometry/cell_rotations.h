#pragma once
// As-rigid-as-possible's local step (Sorkine & Alexa 2007) on its own: each vertex's best rotation
// of its one-ring (cotangent weights) from one shape to another, and the Laplacian that a shape's
// one-rings have when each is turned by its vertex's rotation. ArapDeformer (geometry/arap.h)
// turns the rest this way; the thin plate over the surface (fit/handle_plate.h) turns the blend
// of the components, so that a limb the handles swing keeps the blend's local shape instead of
// being sheared by a carry that only translates.
#include <Eigen/Core>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/geometry/cotangent_laplacian.h"

namespace sdg {

// The proper rotation R nearest to the cell covariance S = sum_j w_j e_j d_j^T (e from the first
// shape, d from the second): R = V U^T from S's SVD, a reflection fixed by flipping the axis of
// the smallest singular value. Then R e_j comes closest to d_j.
Eigen::Matrix3d cellRotation(const Eigen::Matrix3d& covariance);

// Per vertex, the best rotation of its one-ring from `from` to `to` (both V x 3); the identity
// for a vertex without weighted neighbours.
std::vector<Eigen::Matrix3d> cellRotations(const CotangentLaplacian& laplacian, const Positions& from, const Positions& to);

// sum_j w_ij ((R_i + R_j) / 2 - I) (s_i - s_j) per vertex i (V x 3): how far the one-rings of
// `shape` turned by `rotations` are from its own, in the Laplacian's form (L_ii = sum_j w_ij,
// L_ij = -w_ij). 0 when every rotation is the identity.
Positions turnedLaplacianChange(const CotangentLaplacian& laplacian, const std::vector<Eigen::Matrix3d>& rotations,
                                const Positions& shape);

}  // namespace sdg
