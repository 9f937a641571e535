// Rotation log/exp in the paper's basis: stability at 0 and pi, and the basis convention.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "sparsedg/geometry/rotation.h"

using namespace sdg;

namespace {

const double kPi = std::acos(-1.0);

Eigen::Vector3d randomAxis(std::mt19937_64& rng) {
    std::normal_distribution<double> normal;
    return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
}

// Includes the series threshold (1e-4), the branch switch at pi/2 and the neighbourhood of pi.
std::vector<double> testAngles(std::mt19937_64& rng) {
    std::vector<double> angles = {0.0,          1e-12,        1e-8,           1e-4 * (1 - 1e-9), 1e-4,
                                  1e-4 * (1 + 1e-9), 1e-3,   0.5,            1.0,             kPi / 2 - 1e-9,
                                  kPi / 2,      kPi / 2 + 1e-9, 2.0,          3.0,             kPi - 1e-3,
                                  kPi - 1e-6,   kPi - 1e-9,   kPi - 1e-12,    kPi};
    std::uniform_real_distribution<double> uniform(0.0, kPi);
    for (int i = 0; i < 200; ++i) angles.push_back(uniform(rng));
    return angles;
}

}  // namespace

TEST_CASE("rotationLog follows the paper's basis: u = ((log U)_01, (log U)_02, (log U)_12)", "[rotation]") {
    const double a = 1e-3;
    // About z: log U = a [[0,-1,0],[1,0,0],[0,0,0]], so u1 = (log U)_01 = -a.
    Eigen::Vector3d u = rotationLog(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    CHECK((u - Eigen::Vector3d(-a, 0, 0)).cwiseAbs().maxCoeff() < 1e-15);
    u = rotationLog(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix());
    CHECK((u - Eigen::Vector3d(0, a, 0)).cwiseAbs().maxCoeff() < 1e-15);
    u = rotationLog(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix());
    CHECK((u - Eigen::Vector3d(0, 0, -a)).cwiseAbs().maxCoeff() < 1e-15);

    // Against Eigen's general matrix logarithm for random rotations.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> uniform(0.01, 3.0);
    for (int i = 0; i < 50; ++i) {
        const Eigen::Matrix3d r = Eigen::AngleAxisd(uniform(rng), randomAxis(rng)).toRotationMatrix();
        const Eigen::Matrix3d log = r.log();
        const Eigen::Vector3d expected(log(0, 1), log(0, 2), log(1, 2));
        INFO("case " << i);
        CHECK((rotationLog(r) - expected).cwiseAbs().maxCoeff() < 1e-12);
        // exp(u) must be exactly the matrix exponential of the same skew matrix.
        CHECK((rotationExp(expected) - log.exp()).cwiseAbs().maxCoeff() < 1e-12);
    }
}

TEST_CASE("axis-angle and paper basis convert as u = (-w_z, w_y, -w_x)", "[rotation]") {
    const Eigen::Vector3d w(0.1, 0.2, 0.3);
    CHECK(axisAngleToPaper(w) == Eigen::Vector3d(-0.3, 0.2, -0.1));
    CHECK(paperToAxisAngle(axisAngleToPaper(w)) == w);
    // Consistent with log: the axis-angle vector of a rotation maps to its paper vector.
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, axis).toRotationMatrix();
    CHECK((paperToAxisAngle(rotationLog(r)) - 0.7 * axis).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("U -> u -> U round trip is exact to 1e-12 for angles 0..pi", "[rotation]") {
    std::mt19937_64 rng(11);
    double worst = 0.0, worstAngleError = 0.0;
    for (double angle : testAngles(rng)) {
        for (int i = 0; i < 5; ++i) {
            const Eigen::Vector3d axis = randomAxis(rng);
            const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
            const Eigen::Vector3d u = rotationLog(r);
            const double error = (rotationExp(u) - r).cwiseAbs().maxCoeff();
            worst = std::max(worst, error);
            worstAngleError = std::max(worstAngleError, std::abs(u.norm() - angle));
            INFO("angle " << angle << " axis " << axis.transpose());
            CHECK(error < 1e-12);
            CHECK(std::abs(u.norm() - angle) < 1e-12);
        }
    }
    WARN("U -> u -> U max abs error " << worst << ", angle error " << worstAngleError);
}

TEST_CASE("u -> U -> u round trip is exact to 1e-12 for angles up to pi - 1e-6", "[rotation]") {
    std::mt19937_64 rng(13);
    double worst = 0.0;
    for (double angle : testAngles(rng)) {
        if (angle > kPi - 1e-6) continue;
        for (int i = 0; i < 5; ++i) {
            const Eigen::Vector3d u = angle * randomAxis(rng);
            const Eigen::Vector3d back = rotationLog(rotationExp(u));
            const double error = (back - u).cwiseAbs().maxCoeff();
            worst = std::max(worst, error);
            INFO("angle " << angle << " u " << u.transpose());
            CHECK(error < 1e-12);
        }
    }
    WARN("u -> U -> u max abs error " << worst);
}

TEST_CASE("rotationExp is a proper rotation and matches Rodrigues across the series threshold", "[rotation]") {
    std::mt19937_64 rng(17);
    for (double angle : {0.0, 1e-9, 5e-5, 1e-4 * (1 - 1e-12), 1e-4, 1e-4 * (1 + 1e-12), 2e-4, 1.0, 3.1}) {
        const Eigen::Vector3d axis = randomAxis(rng);
        const Eigen::Matrix3d r = rotationExp(axisAngleToPaper(angle * axis));
        const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
        INFO("angle " << angle);
        CHECK((r - expected).cwiseAbs().maxCoeff() < 1e-15);
        CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-15);
        CHECK(std::abs(r.determinant() - 1.0) < 1e-15);
    }
}

TEST_CASE("rotationLog at exactly pi returns an angle of pi about the right axis", "[rotation]") {
    for (const Eigen::Vector3d& axis :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
          Eigen::Vector3d(1, 1, 1).normalized(), Eigen::Vector3d(-0.3, 0.9, 0.1).normalized()}) {
        const Eigen::Matrix3d r = Eigen::AngleAxisd(kPi, axis).toRotationMatrix();
        const Eigen::Vector3d w = paperToAxisAngle(rotationLog(r));
        INFO("axis " << axis.transpose() << " w " << w.transpose());
        CHECK(std::abs(w.norm() - kPi) < 1e-14);
        // Either sign is the same rotation at pi.
        CHECK(std::abs(std::abs(w.normalized().dot(axis)) - 1.0) < 1e-14);
    }
}
