// The derivatives of the deformation-gradient features (geometry/rotation_derivatives.h) against
// central finite differences: the SO(3) right Jacobian on both sides of its series switch, the
// stretch basis, and dvec(J)/dq of a triangle for the linear and the log stretch, at the rest
// pose, at repeated and close eigenvalues and at random features.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/rotation.h"
#include "sparsedg/geometry/rotation_derivatives.h"

using namespace sdg;

namespace {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// The axis-angle exponential and logarithm, independently of the code under test (Eigen's).
Eigen::Matrix3d expAxisAngle(const Eigen::Vector3d& w) {
    const double t = w.norm();
    return t == 0 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(t, w / t).toRotationMatrix();
}
Eigen::Vector3d logAxisAngle(const Eigen::Matrix3d& r) {
    const Eigen::AngleAxisd a(r);
    return a.angle() * a.axis();
}

// d/dw_m of log(exp(w)^T exp(w + h e_m)), centrally: J_r(w) e_m.
Eigen::Matrix3d rightJacobianByDifferences(const Eigen::Vector3d& w, double h) {
    Eigen::Matrix3d jr;
    const Eigen::Matrix3d rt = expAxisAngle(w).transpose();
    for (int m = 0; m < 3; ++m) {
        const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(m);
        jr.col(m) = (logAxisAngle(rt * expAxisAngle(w + step)) - logAxisAngle(rt * expAxisAngle(w - step))) / (2 * h);
    }
    return jr;
}

// dvec(J)/dq by central differences of decodeTriangleFeatures' J.
Matrix9d featureDerivativeByDifferences(const Vector9d& q, StretchRepresentation stretch, double h) {
    Matrix9d d;
    for (int m = 0; m < 9; ++m) {
        Vector9d plus = q, minus = q;
        plus(m) += h;
        minus(m) -= h;
        Eigen::Matrix3d jp, jm;
        decodeTriangleFeatures(plus.data(), stretch, jp, nullptr);
        decodeTriangleFeatures(minus.data(), stretch, jm, nullptr);
        const Eigen::Matrix3d dj = (jp - jm) / (2 * h);
        d.col(m) = Eigen::Map<const Vector9d>(dj.data());
    }
    return d;
}

// Checks J and dvec(J)/dq at q: the derivative-free call gives the same J, the derivative matches
// the differences.
void checkFeatureDerivative(const Vector9d& q, StretchRepresentation stretch) {
    Eigen::Matrix3d j, plain;
    Matrix9d derivative;
    decodeTriangleFeatures(q.data(), stretch, j, &derivative);
    decodeTriangleFeatures(q.data(), stretch, plain, nullptr);
    CHECK(j == plain);
    const Matrix9d numeric = featureDerivativeByDifferences(q, stretch, 1e-5);
    INFO("q = " << q.transpose() << "\nanalytic:\n" << derivative << "\nnumeric:\n" << numeric);
    CHECK((derivative - numeric).cwiseAbs().maxCoeff() < 1e-6 * std::max(1.0, numeric.cwiseAbs().maxCoeff()));
    // J is the features' decoding (deformation_gradient.h), whichever way it is computed.
    CHECK((j - gradientFromFeature(q.transpose(), stretch)).cwiseAbs().maxCoeff() < 1e-12);
}

}  // namespace

TEST_CASE("skew is the cross-product matrix", "[rotation_derivatives]") {
    const Eigen::Vector3d v(0.3, -1.2, 2.5), a(-0.7, 0.1, 0.9);
    CHECK((skew(v) * a - v.cross(a)).norm() < 1e-15);
    CHECK(skew(v).transpose() == -skew(v));
}

TEST_CASE("the SO(3) right Jacobian matches finite differences, on both sides of its series", "[rotation_derivatives]") {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    for (double angle : {0.0, 1e-5, 5e-3, 0.0099, 0.0101, 0.3, 1.0, 2.0, 3.0}) {
        const Eigen::Vector3d w = angle * axis;
        INFO("angle " << angle);
        CHECK((rotationRightJacobian(w) - rightJacobianByDifferences(w, 1e-6)).cwiseAbs().maxCoeff() < 1e-8);
    }
    CHECK(rotationRightJacobian(Eigen::Vector3d::Zero()) == Eigen::Matrix3d::Identity());
    // The series and the closed form agree where they meet (t = 1e-2).
    const Eigen::Matrix3d below = rotationRightJacobian((1e-2 - 1e-12) * axis), above = rotationRightJacobian((1e-2 + 1e-12) * axis);
    CHECK((below - above).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("sinhc is sinh(x)/x without cancellation near 0", "[rotation_derivatives]") {
    CHECK(sinhc(0.0) == 1.0);
    for (double x : {-2.0, -0.5, 2e-3, 0.7, 3.0}) CHECK(sinhc(x) == Approx(std::sinh(x) / x).epsilon(1e-15));
    CHECK(sinhc(1e-3 - 1e-12) == Approx(sinhc(1e-3 + 1e-12)).epsilon(1e-14));
    CHECK(sinhc(-1e-4) == sinhc(1e-4));
}

TEST_CASE("the stretch basis is the derivative of the linear stretch matrix", "[rotation_derivatives]") {
    const Vector6d p = (Vector6d() << 0.3, -0.2, 0.1, 0.05, -0.4, 0.25).finished();
    Eigen::Matrix3d sum = Eigen::Matrix3d::Identity();
    for (int m = 0; m < 6; ++m) {
        const Eigen::Matrix3d b = stretchBasis(m);
        CHECK(b == b.transpose());
        CHECK(b.cwiseAbs().sum() > 0);
        sum += p(m) * b;
    }
    CHECK((sum - stretchMatrix(p)).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("a triangle's J and its derivative in its features match finite differences, linear and log stretch", "[rotation_derivatives]") {
    std::mt19937 random(29);
    std::uniform_real_distribution<double> uniform(-0.6, 0.6);
    for (StretchRepresentation stretch : {StretchRepresentation::Linear, StretchRepresentation::Log}) {
        INFO((stretch == StretchRepresentation::Log ? "log" : "linear"));
        // The rest pose: J = I, and for the log stretch every eigenvalue repeated.
        checkFeatureDerivative(Vector9d::Zero(), stretch);
        // A rotation only, near pi.
        Vector9d turned = Vector9d::Zero();
        turned.head<3>() = axisAngleToPaper(Eigen::Vector3d(0, 0, 2.9));
        checkFeatureDerivative(turned, stretch);
        // A stretch with two equal eigenvalues (diagonal 0.2, 0.2, -0.1) and one with two close ones.
        const Eigen::Matrix3d frame = expAxisAngle(Eigen::Vector3d(0.4, -0.3, 0.8));
        const auto stretched = [&](const Eigen::Vector3d& a) {
            Vector9d q = Vector9d::Zero();
            q.head<3>() << 0.2, 0.1, -0.3;
            const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() + frame * a.asDiagonal() * frame.transpose();
            q.tail<6>() = stretchVector(p);
            return q;
        };
        checkFeatureDerivative(stretched(Eigen::Vector3d(0.2, 0.2, -0.1)), stretch);
        checkFeatureDerivative(stretched(Eigen::Vector3d(0.2, 0.2 + 1e-4, -0.1)), stretch);
        checkFeatureDerivative(stretched(Eigen::Vector3d(0.2, 0.2 + 2e-3, -0.1)), stretch);  // beyond the divided difference's switch
        for (int trial = 0; trial < 20; ++trial) {
            Vector9d q;
            for (int m = 0; m < 9; ++m) q(m) = uniform(random);
            checkFeatureDerivative(q, stretch);
        }
    }
    // The linear stretch's J is exp(u) P(p) as the features' definition says.
    Vector9d q;
    q << 0.1, -0.3, 0.2, 0.05, 0.1, -0.2, 0.3, 0.0, 0.15;
    Eigen::Matrix3d j;
    decodeTriangleFeatures(q.data(), StretchRepresentation::Linear, j, nullptr);
    CHECK((j - rotationExp(q.head<3>()) * stretchMatrix(q.tail<6>())).cwiseAbs().maxCoeff() < 1e-15);
    // The log stretch of p = 0 is the identity: J is the rotation.
    q.tail<6>().setZero();
    decodeTriangleFeatures(q.data(), StretchRepresentation::Log, j, nullptr);
    CHECK((j - rotationExp(q.head<3>())).cwiseAbs().maxCoeff() < 1e-15);
}
