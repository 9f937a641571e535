#include "sparsedg/geometry/deformation_gradient.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/rotation.h"

namespace sdg {

namespace {

using Matrix32d = Eigen::Matrix<double, 3, 2>;

Matrix32d edgeMatrix(const Positions& x, int a, int b, int c) {
    Matrix32d e;
    e.col(0) = (x.row(b) - x.row(a)).transpose();
    e.col(1) = (x.row(c) - x.row(a)).transpose();
    return e;
}

// Polar decomposition of a gradient with J n = 0 from its tangent block G = J T (T = [t1 t2],
// t1 x t2 = n), about ten times faster than the 3x3 SVD. With C = G^T G and s = sqrt(det C),
// sqrt(C) = (C + s I) / sqrt(tr C + 2 s) in closed form; U T = G C^-1/2 and U n = U t1 x U t2.
// Returns false when G is nearly rank-deficient (condition above ~1e4), where the SVD is needed.
bool tangentPolar(const Eigen::Matrix3d& j, const Matrix32d& t, const Eigen::Vector3d& n, PolarDecomposition& out) {
    const Matrix32d g = j * t;
    const double a = g.col(0).squaredNorm(), b = g.col(0).dot(g.col(1)), c = g.col(1).squaredNorm();
    // |g1 x g2| keeps its relative precision where a c - b^2 cancels.
    const double s = g.col(0).cross(g.col(1)).norm();
    if (!(s > 1e-4 * (a + c))) return false;
    const double root = std::sqrt(a + c + 2.0 * s);
    const double scale = 1.0 / (s * root);
    const Eigen::Vector3d u1 = ((c + s) * g.col(0) - b * g.col(1)) * scale;
    const Eigen::Vector3d u2 = ((a + s) * g.col(1) - b * g.col(0)) * scale;
    out.rotation = u1 * t.col(0).transpose() + u2 * t.col(1).transpose() + u1.cross(u2) * n.transpose();
    Eigen::Matrix2d h;
    h << a + s, b, b, c + s;
    out.stretch = t * (h / root) * t.transpose() + n * n.transpose();
    return true;
}

}  // namespace

PolarDecomposition polarDecomposition(const Eigen::Matrix3d& gradient, const Eigen::Vector3d& normal) {
    // A square input needs no QR preconditioning.
    const Eigen::JacobiSVD<Eigen::Matrix3d, Eigen::NoQRPreconditioner> svd(
        gradient, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d& a = svd.matrixU();
    const Eigen::Matrix3d& b = svd.matrixV();
    // Flipping the smallest singular pair makes U proper for reflections and flat frames alike.
    const double d = (a * b.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
    const Eigen::Vector3d flip(1.0, 1.0, d);

    PolarDecomposition result;
    result.rotation = a * flip.asDiagonal() * b.transpose();
    const Eigen::Matrix3d s = b * svd.singularValues().cwiseProduct(flip).asDiagonal() * b.transpose();
    // J n = 0 makes S singular; adding n n^T maps the reference to P = I (docs/method.md section 4).
    result.stretch = 0.5 * (s + s.transpose()) + normal * normal.transpose();
    return result;
}

Eigen::Matrix<double, 6, 1> stretchVector(const Eigen::Matrix3d& p) {
    Eigen::Matrix<double, 6, 1> v;
    v << p(0, 0) - 1.0, p(1, 1) - 1.0, p(2, 2) - 1.0, p(0, 1), p(0, 2), p(1, 2);
    return v;
}

Eigen::Matrix3d stretchMatrix(const Eigen::Matrix<double, 6, 1>& v) {
    Eigen::Matrix3d p;
    p << 1.0 + v(0), v(3), v(4),
        v(3), 1.0 + v(1), v(5),
        v(4), v(5), 1.0 + v(2);
    return p;
}

Eigen::Matrix<double, 6, 1> encodeStretch(const Eigen::Matrix3d& stretch, StretchRepresentation representation) {
    if (representation == StretchRepresentation::Linear) return stretchVector(stretch);
    // P is symmetric positive definite (eigenvalues s1, s2 and 1 along n); a collapsed triangle
    // has s2 = 0, whose log is clamped so that the features stay finite.
    // The closed-form 3x3 solver: the iterative one costs ~1 us a triangle, too slow for poses.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(stretch);
    const Eigen::Vector3d logs = eig.eigenvalues().cwiseMax(1e-12).array().log();
    const Eigen::Matrix3d l = eig.eigenvectors() * logs.asDiagonal() * eig.eigenvectors().transpose();
    return stretchVector(l + Eigen::Matrix3d::Identity());
}

Eigen::Matrix3d decodeStretch(const Eigen::Matrix<double, 6, 1>& p, StretchRepresentation representation) {
    if (representation == StretchRepresentation::Linear) return stretchMatrix(p);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(stretchMatrix(p) - Eigen::Matrix3d::Identity());
    const Eigen::Vector3d exps = eig.eigenvalues().array().exp();
    return eig.eigenvectors() * exps.asDiagonal() * eig.eigenvectors().transpose();
}

Eigen::Matrix3d gradientFromFeature(const Eigen::Matrix<double, 1, 9>& q, StretchRepresentation representation) {
    const Eigen::Vector3d u = q.head<3>().transpose();
    const Eigen::Matrix<double, 6, 1> p = q.tail<6>().transpose();
    return rotationExp(u) * decodeStretch(p, representation);
}

DeformationGradients::DeformationGradients(const Positions& reference, const Triangles& faces)
    : faces_(faces), vertexCount_(static_cast<int>(reference.rows())) {
    const int m = static_cast<int>(faces.rows());
    if (faces.size() > 0 && (faces.minCoeff() < 0 || faces.maxCoeff() >= reference.rows()))
        throw InputError("deformation gradients: a face index is out of range");
    pseudoInverse_.resize(m);
    normals_.resize(m);
    tangents_.resize(m);
#pragma omp parallel for schedule(static)
    for (int f = 0; f < m; ++f) {
        const Matrix32d v = edgeMatrix(reference, faces(f, 0), faces(f, 1), faces(f, 2));
        // Householder QR keeps R^-1 Q2^T accurate for slivers; its sign choices cancel out.
        const Eigen::HouseholderQR<Matrix32d> qr(v);
        const Matrix32d q2 = qr.householderQ() * Matrix32d::Identity();
        const Eigen::Matrix2d r = qr.matrixQR().topRows<2>().triangularView<Eigen::Upper>();
        pseudoInverse_[f] = r.triangularView<Eigen::Upper>().solve(q2.transpose());
        normals_[f] = v.col(0).cross(v.col(1)).normalized();
        tangents_[f].col(0) = v.col(0).normalized();
        tangents_[f].col(1) = normals_[f].cross(tangents_[f].col(0));
    }
}

Eigen::Matrix3d DeformationGradients::gradient(int triangle, const Positions& frame) const {
    const Matrix32d v = edgeMatrix(frame, faces_(triangle, 0), faces_(triangle, 1), faces_(triangle, 2));
    return v * pseudoInverse_[triangle];
}

Matrix3dList DeformationGradients::gradients(const Positions& frame) const {
    if (frame.rows() != vertexCount_)
        throw InputError("deformation gradients: the frame has " + std::to_string(frame.rows()) +
                         " vertices, the reference " + std::to_string(vertexCount_));
    const int m = triangleCount();
    Matrix3dList result(m);
#pragma omp parallel for schedule(static)
    for (int f = 0; f < m; ++f) result[f] = gradient(f, frame);
    return result;
}

Features DeformationGradients::features(const Positions& frame, StretchRepresentation stretch) const {
    if (frame.rows() != vertexCount_)
        throw InputError("deformation gradients: the frame has " + std::to_string(frame.rows()) +
                         " vertices, the reference " + std::to_string(vertexCount_));
    const int m = triangleCount();
    Features q(m, 9);
#pragma omp parallel for schedule(static)
    for (int f = 0; f < m; ++f) {
        const Eigen::Matrix3d j = gradient(f, frame);
        PolarDecomposition polar;
        if (!tangentPolar(j, tangents_[f], normals_[f], polar)) polar = polarDecomposition(j, normals_[f]);
        q.row(f).head<3>() = rotationLog(polar.rotation).transpose();
        q.row(f).tail<6>() = encodeStretch(polar.stretch, stretch).transpose();
    }
    return q;
}

Matrix3dList DeformationGradients::gradientsFromFeatures(const Eigen::Ref<const Features>& q,
                                                         StretchRepresentation stretch) const {
    const int m = triangleCount();
    if (q.rows() != m)
        throw InputError("deformation gradients: " + std::to_string(q.rows()) + " feature rows for " +
                         std::to_string(m) + " triangles");
    Matrix3dList result(m);
#pragma omp parallel for schedule(static)
    for (int f = 0; f < m; ++f) result[f] = gradientFromFeature(q.row(f), stretch);
    return result;
}

void DeformationGradients::updateGradientsFromFeatures(const Eigen::Ref<const Features>& q,
                                                       const std::vector<int>& triangles,
                                                       StretchRepresentation stretch, Matrix3dList& gradients) const {
    if (q.rows() != triangleCount() || static_cast<int>(gradients.size()) != triangleCount())
        throw InputError("deformation gradients: features or gradients do not match the " +
                         std::to_string(triangleCount()) + " triangles");
    const int n = static_cast<int>(triangles.size());
#pragma omp parallel for schedule(static) if (n > 2000)
    for (int i = 0; i < n; ++i) gradients[triangles[i]] = gradientFromFeature(q.row(triangles[i]), stretch);
}

}  // namespace sdg
