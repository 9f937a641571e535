#pragma once
// A triangle's deformation gradient J = exp(u) P(p) from its 9 features q = [u; p]
// (docs/method.md section 4) and its derivative dvec(J)/dq: what the weight fit (fit/weight_fit.h)
// and the mesh-based inverse kinematics (fit/mesh_ik.h) linearise the blend with.
#include <Eigen/Core>

#include "sparsedg/geometry/deformation_gradient.h"

namespace sdg {

using Matrix9d = Eigen::Matrix<double, 9, 9>;

// J from q (9 numbers) and, when `derivative` is not null, dvec(J)/dq (9 x 9, vec column-major).
void decodeGradient(const double* q, StretchRepresentation stretch, Eigen::Matrix3d& j, Matrix9d* derivative);

// The skew matrix [v]x (v x a = [v]x a).
Eigen::Matrix3d skewMatrix(const Eigen::Vector3d& v);

}  // namespace sdg
