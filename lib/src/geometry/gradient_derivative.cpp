// A triangle's gradient from its features and the derivative (see the header).
#include "sparsedg/geometry/gradient_derivative.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "sparsedg/geometry/rotation.h"

namespace sdg {

Eigen::Matrix3d skewMatrix(const Eigen::Vector3d& v) {
    Eigen::Matrix3d s;
    s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return s;
}

namespace {

using Vector9d = Eigen::Matrix<double, 9, 1>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// Right Jacobian of the SO(3) exponential: exp(w + dw) = exp(w) exp([J_r(w) dw]x) to first order,
// J_r = I - (1 - cos t)/t^2 [w]x + (t - sin t)/t^3 [w]x^2, with series below t = 1e-2.
Eigen::Matrix3d rotationRightJacobian(const Eigen::Vector3d& w) {
    const double t2 = w.squaredNorm();
    double b, c;
    if (t2 < 1e-4) {
        b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
        c = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
    } else {
        const double t = std::sqrt(t2), sh = std::sin(0.5 * t);
        b = 2.0 * sh * sh / t2;
        c = (t - std::sin(t)) / (t2 * t);
    }
    const Eigen::Matrix3d k = skewMatrix(w);
    return Eigen::Matrix3d::Identity() - b * k + c * (k * k);
}

// sinh(x)/x without cancellation near 0.
double sinhc(double x) {
    if (std::abs(x) < 1e-3) {
        const double x2 = x * x;
        return 1.0 + x2 / 6.0 + x2 * x2 / 120.0;
    }
    return std::sinh(x) / x;
}

// The symmetric basis matrix of stretch feature m (dP/dp_m; p = (a, b, c, d, e, f) as stretchVector).
Eigen::Matrix3d stretchBasis(int m) {
    Vector6d e = Vector6d::Zero();
    e(m) = 1.0;
    return stretchMatrix(e) - Eigen::Matrix3d::Identity();
}

}  // namespace


// J = exp(u) P(p) of one triangle's features and, when asked, dvec(J)/dq (9 x 9, vec column-major).
// The log stretch P = exp(A) has the Daleckii-Krein derivative Q (F o (Q^T dA Q)) Q^T with
// F_ij = (e^li - e^lj)/(li - lj), for close eigenvalues e^((li+lj)/2) sinhc((li-lj)/2): exact
// for repeated eigenvalues (the rest pose, A = 0, has F = 1 everywhere).
void decodeGradient(const double* q, StretchRepresentation stretch, Eigen::Matrix3d& j, Matrix9d* derivative) {
    const Eigen::Vector3d u(q[0], q[1], q[2]);
    const Vector6d p = Eigen::Map<const Vector6d>(q + 3);
    const Eigen::Matrix3d r = rotationExp(u);
    Eigen::Matrix3d s, eigenvectors, f;
    if (stretch == StretchRepresentation::Linear) {
        s = stretchMatrix(p);
    } else {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
        eig.computeDirect(stretchMatrix(p) - Eigen::Matrix3d::Identity());
        const Eigen::Vector3d l = eig.eigenvalues();
        eigenvectors = eig.eigenvectors();
        const Eigen::Vector3d e = l.array().exp();
        s = eigenvectors * e.asDiagonal() * eigenvectors.transpose();
        if (derivative)
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) {
                    // The divided difference loses at most eps / |la - lb| where it is used.
                    const double gap = l(a) - l(b);
                    f(a, b) = std::abs(gap) > 1e-3 ? (e(a) - e(b)) / gap : std::sqrt(e(a) * e(b)) * sinhc(0.5 * gap);
                }
    }
    j = r * s;
    if (!derivative) return;
    // Rotation: dJ/du_m = R [J_r dw_m]x S with dw_m = paperToAxisAngle(e_m).
    const Eigen::Matrix3d jr = rotationRightJacobian(paperToAxisAngle(u));
    for (int m = 0; m < 3; ++m) {
        const Eigen::Matrix3d dj = r * skewMatrix(jr * paperToAxisAngle(Eigen::Vector3d::Unit(m))) * s;
        derivative->col(m) = Eigen::Map<const Vector9d>(dj.data());
    }
    if (stretch == StretchRepresentation::Linear) {
        for (int m = 0; m < 6; ++m) {
            const Eigen::Matrix3d dj = r * stretchBasis(m);
            derivative->col(3 + m) = Eigen::Map<const Vector9d>(dj.data());
        }
        return;
    }
    const Eigen::Matrix3d rq = r * eigenvectors;
    for (int m = 0; m < 6; ++m) {
        const Eigen::Matrix3d x = (eigenvectors.transpose() * stretchBasis(m) * eigenvectors).cwiseProduct(f);
        const Eigen::Matrix3d dj = rq * x * eigenvectors.transpose();
        derivative->col(3 + m) = Eigen::Map<const Vector9d>(dj.data());
    }
}

}  // namespace sdg
