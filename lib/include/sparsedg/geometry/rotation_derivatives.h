#pragma once
// Derivatives of the deformation-gradient features (docs/method.md section 4): the SO(3)
// exponential's right Jacobian and the derivative of a triangle's J = exp(u) P(p) with respect
// to its 9 features, for the linear and the log stretch. The weight fit's Gauss-Newton steps
// (fit/weight_fit.h) are built on them.
#include <Eigen/Core>

#include "sparsedg/geometry/deformation_gradient.h"

namespace sdg {

// [v]x: the cross-product matrix, [v]x a = v x a.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

// Right Jacobian of the SO(3) exponential: exp(w + dw) = exp(w) exp([J_r(w) dw]x) to first order,
// J_r = I - (1 - cos t)/t^2 [w]x + (t - sin t)/t^3 [w]x^2 (t = |w|, axis-angle), with series
// below t = 1e-2.
Eigen::Matrix3d rotationRightJacobian(const Eigen::Vector3d& w);

// sinh(x)/x without cancellation near 0.
double sinhc(double x);

// The symmetric basis matrix of stretch feature m (dP/dp_m; p = (a, b, c, d, e, f) as
// stretchVector): stretchMatrix(e_m) - I.
Eigen::Matrix3d stretchBasis(int m);

// J = exp(u) P(p) of one triangle's features q = (u, p) (9 numbers: the paper-basis rotation u,
// then the stretch p in `stretch`'s representation) and, when `derivative` is given,
// dvec(J)/dq (9 x 9, vec column-major), exact (no finite differences).
void decodeTriangleFeatures(const double* q, StretchRepresentation stretch, Eigen::Matrix3d& j,
                            Eigen::Matrix<double, 9, 9>* derivative);

}  // namespace sdg
