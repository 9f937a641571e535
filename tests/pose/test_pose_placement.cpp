// Placement of edited deformation-gradient poses: the regions an edit leaves undeformed stay where
// they are in the reference, instead of the whole mesh sliding to keep the centroid.
#include <Eigen/Geometry>
#include <cmath>

#include "../support.h"
#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/mesh_validation.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/pose/pose_placement.h"

using namespace sdg;

namespace {

double diagonal(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

// A 3 x 0.3 x 0.3 bar whose last third bends by `angle` about a hinge at x = 2 (blended over
// 0.2 so that the hinge triangles stretch smoothly).
Positions bentBar(const Positions& rest, double angle) {
    Positions bent = rest;
    for (Eigen::Index v = 0; v < rest.rows(); ++v) {
        const double x = rest(v, 0);
        const double t = std::clamp((x - 1.9) / 0.2, 0.0, 1.0);
        if (t == 0) continue;
        const Eigen::AngleAxisd r(angle * t, Eigen::Vector3d::UnitY());
        const Eigen::Vector3d hinge(1.9, 0.15, 0.15);
        bent.row(v) = (r * (rest.row(v).transpose() - hinge) + hinge).transpose();
    }
    return bent;
}

// A one-component deformation-gradient decomposition whose component is exactly the bent bar.
Decomposition bendComponent(const TriangleMesh& bar, const Positions& bent) {
    Decomposition d;
    d.settings.method = Method::DeformationGradient;
    d.faces = bar.faces;
    d.reference = bar.vertices;
    d.frameNames = {"rest", "bent"};
    const Features q = DeformationGradients(bar.vertices, bar.faces).features(bent, d.settings.stretch);
    d.solution.components = Eigen::Map<const Eigen::RowVectorXd>(q.data(), q.size());
    d.solution.weights = Eigen::MatrixXd(2, 1);
    d.solution.weights << 0.0, 1.0;
    return d;
}

}  // namespace

TEST_CASE("anchor weights: 1 where a vertex's triangles are undeformed, small where they deform", "[placement]") {
    const TriangleMesh bar = test::box(3, 0.3, 0.3, 30, 3, 3);
    const Positions bent = bentBar(bar.vertices, 1.0);
    const Features q = DeformationGradients(bar.vertices, bar.faces).features(bent, StretchRepresentation::Log);
    int count = 0;
    const std::vector<int> labels = vertexComponents(bar.faces, static_cast<int>(bar.vertices.rows()), &count);
    const Eigen::VectorXd a = anchorWeights(q, bar.faces, labels, count);
    for (Eigen::Index v = 0; v < bar.vertices.rows(); ++v) {
        if (bar.vertices(v, 0) < 1.8) CHECK(a(v) == 1.0);
        if (bar.vertices(v, 0) > 2.2) CHECK(a(v) < 1e-3);  // rotated by 1 rad: |q|^2 / sigma^2 ~ 1e4
    }
}

TEST_CASE("a rigidly translated pose with no deformation goes back onto the reference", "[placement]") {
    const TriangleMesh bar = test::box(3, 0.3, 0.3, 12, 2, 2);
    Positions moved = bar.vertices;
    moved.rowwise() += Eigen::RowVector3d(0.4, -1.0, 2.5);
    int count = 0;
    const std::vector<int> labels = vertexComponents(bar.faces, static_cast<int>(moved.rows()), &count);
    placeOnUndeformedRegions(moved, bar.vertices, Eigen::VectorXd::Ones(moved.rows()), labels, count);
    CHECK((moved - bar.vertices).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("bending one end of a bar leaves the rest of it in place", "[placement]") {
    const TriangleMesh bar = test::box(3, 0.3, 0.3, 30, 3, 3);
    const Positions bent = bentBar(bar.vertices, 1.0);
    const Decomposition d = bendComponent(bar, bent);
    const PoseModel model(d);
    const Positions pose = model.pose(Eigen::VectorXd::Ones(1));
    // The centroid rule (what frames use): the same shape, slid so that its centroid is the rest's.
    const Positions centred = model.poseNormalised(Eigen::VectorXd::Ones(1), &d.reference);
    const double diag = diagonal(bar.vertices);
    double staticWorst = 0, centredWorst = 0, shapeError = 0;
    for (Eigen::Index v = 0; v < pose.rows(); ++v) {
        if (bar.vertices(v, 0) < 1.8) {
            staticWorst = std::max(staticWorst, (pose.row(v) - bar.vertices.row(v)).norm());
            centredWorst = std::max(centredWorst, (centred.row(v) - bar.vertices.row(v)).norm());
        }
        shapeError = std::max(shapeError, (pose.row(v) - bent.row(v)).norm());
    }
    INFO("undeformed part moved by " << staticWorst / diag << " (centroid rule: " << centredWorst / diag << ") of the diagonal");
    CHECK(centredWorst > 0.02 * diag);  // the sliding this placement removes
    CHECK(staticWorst < 1e-3 * diag);
    CHECK(shapeError < 1e-3 * diag);  // and the pose is the bent bar itself
    // The weights at 0 give the reference exactly.
    CHECK((model.pose(Eigen::VectorXd::Zero(1)) - bar.vertices).cwiseAbs().maxCoeff() < 1e-9 * diag);
}

TEST_CASE("bending a band across a bar keeps the heavier undeformed side in place", "[placement]") {
    // The component bends only the band 0.9 < x < 1.2 and leaves both sides undeformed (q = 0), as
    // a component that takes a joint's rotation and not the limb beyond it does: the sides move
    // apart, so one of them has to move; it should be the lighter (left) one, not both.
    const TriangleMesh bar = test::box(3, 0.3, 0.3, 30, 3, 3);
    Positions bandBent = bar.vertices;
    for (Eigen::Index v = 0; v < bar.vertices.rows(); ++v) {
        const double t = std::clamp((bar.vertices(v, 0) - 0.9) / 0.3, 0.0, 1.0);
        const Eigen::AngleAxisd r(0.6 * t, Eigen::Vector3d::UnitY());
        const Eigen::Vector3d hinge(0.9, 0.15, 0.15);
        bandBent.row(v) = (r * (bar.vertices.row(v).transpose() - hinge) + hinge).transpose();
    }
    Features q = DeformationGradients(bar.vertices, bar.faces).features(bandBent, StretchRepresentation::Log);
    for (Eigen::Index t = 0; t < bar.faces.rows(); ++t) {
        double x = 0;
        for (int j = 0; j < 3; ++j) x += bar.vertices(bar.faces(t, j), 0) / 3;
        if (x > 1.2) q.row(t).setZero();  // the right side keeps its orientation: only the band bends
    }
    Decomposition d = bendComponent(bar, bar.vertices);
    d.solution.components = Eigen::Map<const Eigen::RowVectorXd>(q.data(), q.size());
    const PoseModel model(d);
    const Positions pose = model.pose(Eigen::VectorXd::Ones(1));
    const double diag = diagonal(bar.vertices);
    double rightWorst = 0, leftLeast = 1e30;
    for (Eigen::Index v = 0; v < pose.rows(); ++v) {
        const double moved = (pose.row(v) - bar.vertices.row(v)).norm();
        if (bar.vertices(v, 0) > 1.3) rightWorst = std::max(rightWorst, moved);
        if (bar.vertices(v, 0) < 0.8) leftLeast = std::min(leftLeast, moved);
    }
    INFO("right side moved by " << rightWorst / diag << ", left side by at least " << leftLeast / diag << " of the diagonal");
    // Not exactly still: a band rotated next to an unrotated side is not the gradient of any
    // mesh, so the least-squares solve bends the side near the band a little.
    CHECK(rightWorst < 0.01 * diag);  // below the moving share's threshold
    CHECK(leftLeast > 0.02 * diag);   // the band does bend the sides apart
    // With both sides counted (the mean rule), the heavier side would move as well.
    PosePlacement both;
    both.heaviestRegionOnly = false;
    Positions meanPlaced = model.poseNormalised(Eigen::VectorXd::Ones(1), &d.reference);
    int count = 0;
    const std::vector<int> labels = vertexComponents(bar.faces, static_cast<int>(pose.rows()), &count);
    placeOnUndeformedRegions(meanPlaced, d.reference, anchorWeights(q, bar.faces, labels, count, both), labels, count);
    double meanRightWorst = 0;
    for (Eigen::Index v = 0; v < pose.rows(); ++v)
        if (bar.vertices(v, 0) > 1.3) meanRightWorst = std::max(meanRightWorst, (meanPlaced.row(v) - bar.vertices.row(v)).norm());
    CHECK(meanRightWorst > 0.01 * diag);  // the heavier side would count as moving
}
