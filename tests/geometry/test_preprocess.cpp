// Rigid motions of frames: plain Kabsch (--align) and the dominant rigid motion (global motion).
#include <Eigen/Geometry>
#include <cmath>

#include "../support.h"
#include "sparsedg/geometry/preprocess.h"

using namespace sdg;

namespace {

RigidMotion motion(double angle, const Eigen::Vector3d& axis, const Eigen::RowVector3d& translation) {
    RigidMotion m;
    m.rotation = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    m.translation = translation;
    return m;
}

double rotationError(const RigidMotion& a, const RigidMotion& b) {
    return Eigen::AngleAxisd(a.rotation * b.rotation.transpose()).angle();
}

}  // namespace

TEST_CASE("Kabsch recovers a rigid motion, uniform weights change nothing", "[preprocess]") {
    const TriangleMesh bar = test::box(3, 0.4, 0.3, 12, 2, 2);
    const RigidMotion truth = motion(0.7, {1, 2, -0.5}, {0.3, -2, 1});
    const Positions moved = truth.applyInverse(bar.vertices);  // so that truth maps moved onto rest
    const RigidMotion plain = kabsch(moved, bar.vertices);
    CHECK(rotationError(plain, truth) < 1e-10);
    CHECK((plain.translation - truth.translation).norm() < 1e-10);
    const RigidMotion weighted = weightedKabsch(moved, bar.vertices, Eigen::VectorXd::Constant(moved.rows(), 3.5));
    CHECK(rotationError(weighted, plain) < 1e-12);
}

TEST_CASE("the dominant rigid motion is the motion of the largest rigid part", "[preprocess]") {
    // A bar whose first two thirds move rigidly and whose last third also bends by 60 degrees
    // about a hinge: plain Kabsch compromises between the parts, the dominant motion is the trunk's.
    const TriangleMesh bar = test::box(3, 0.3, 0.3, 30, 3, 3);
    Positions articulated = bar.vertices;
    const Eigen::Vector3d hinge(2.0, 0.15, 0.15);
    const Eigen::AngleAxisd bend(M_PI / 3, Eigen::Vector3d::UnitY());
    for (Eigen::Index v = 0; v < articulated.rows(); ++v)
        if (bar.vertices(v, 0) > 2.0) articulated.row(v) = (bend * (bar.vertices.row(v).transpose() - hinge) + hinge).transpose();
    const RigidMotion truth = motion(0.5, {0.2, 1, 0.3}, {1.5, 0.2, -0.7});
    const Positions frame = truth.applyInverse(articulated);
    const RigidMotion plain = kabsch(frame, bar.vertices);
    const RigidMotion dominant = dominantRigidMotion(frame, bar.vertices);
    INFO("rotation error: plain Kabsch " << rotationError(plain, truth) << " rad, dominant " << rotationError(dominant, truth));
    CHECK(rotationError(plain, truth) > 0.05);
    CHECK(rotationError(dominant, truth) < 1e-3);
    CHECK((dominant.translation - truth.translation).norm() < 1e-3 * 3);
    // A purely rigid frame: both are exact.
    const Positions rigid = truth.applyInverse(bar.vertices);
    CHECK(rotationError(dominantRigidMotion(rigid, bar.vertices), truth) < 1e-9);
}

TEST_CASE("Kabsch on points of one line turns it the shortest way, with no spin about it", "[preprocess]") {
    // Points on one line fix every rotation but a spin about it: of all the motions that map
    // them exactly, the one returned turns the line by the angle between the two directions.
    const Eigen::Vector3d along = Eigen::Vector3d(1, 0.3, -0.2).normalized();
    Positions line(5, 3);
    for (int i = 0; i < 5; ++i) line.row(i) = (0.4 * i - 0.7) * along.transpose() + Eigen::RowVector3d(0.1, 0.5, -0.3);
    for (const double angle : {0.0, 0.4, 1.3, 2.5, M_PI}) {
        // Turned about an axis across the line by `angle`, then spun about the turned line.
        const Eigen::Vector3d across = along.cross(Eigen::Vector3d::UnitZ()).normalized();
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, across).toRotationMatrix();
        RigidMotion truth;
        truth.rotation = Eigen::AngleAxisd(0.9, turn * along).toRotationMatrix() * turn;
        truth.translation = Eigen::RowVector3d(0.2, -1.0, 0.6);
        const Positions moved = truth.apply(line);
        for (const bool weighted : {false, true}) {
            const RigidMotion m = weighted ? weightedKabsch(line, moved, Eigen::VectorXd::LinSpaced(5, 1.0, 3.0)) : kabsch(line, moved);
            INFO("angle " << angle << (weighted ? ", weighted" : ""));
            CHECK((m.apply(line) - moved).cwiseAbs().maxCoeff() < 1e-12);
            CHECK(std::abs(m.rotation.determinant() - 1.0) < 1e-12);
            CHECK(std::abs(Eigen::AngleAxisd(m.rotation).angle() - angle) < 1e-9);
        }
    }
    // One point, or all at one place: the translation alone.
    const Positions point = line.topRows(1), moved = point.rowwise() + Eigen::RowVector3d(1, 2, 3);
    const RigidMotion m = kabsch(point, moved);
    CHECK((m.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.0);
    CHECK((m.apply(point) - moved).cwiseAbs().maxCoeff() < 1e-12);
}
