// The edited pose's reconstruction with stiff undeformed triangles (stiffened_reconstruction.h):
// the plain solve at stiffness 0, an integrable field reproduced at any stiffness, and the
// residual of a field that is no mesh's kept in the deformed triangles.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "../support.h"
#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/pose_reconstructor.h"
#include "sparsedg/geometry/stiffened_reconstruction.h"

using namespace sdg;

namespace {

double diagonal(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

// The bar's vertices with x in [from, to] rotated about y by `angle` times a ramp that starts at
// x = from and reaches 1 at x = from + width.
Positions bend(const Positions& rest, double from, double width, double angle) {
    Positions bent = rest;
    for (Eigen::Index v = 0; v < rest.rows(); ++v) {
        const double t = std::clamp((rest(v, 0) - from) / width, 0.0, 1.0);
        const Eigen::AngleAxisd r(angle * t, Eigen::Vector3d::UnitY());
        const Eigen::Vector3d hinge(from, 0.15, 0.15);
        bent.row(v) = (r * (rest.row(v).transpose() - hinge) + hinge).transpose();
    }
    return bent;
}

// Largest distance of the listed vertices from `reference` once their mean offset is removed: how
// much a region that should stay rigid was deformed (its translation is the placement's business).
double shapeChange(const Positions& pose, const Positions& reference, const std::vector<int>& vertices) {
    Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
    for (int v : vertices) mean += pose.row(v) - reference.row(v);
    mean /= static_cast<double>(vertices.size());
    double worst = 0;
    for (int v : vertices) worst = std::max(worst, (pose.row(v) - reference.row(v) - mean).norm());
    return worst;
}

}  // namespace

TEST_CASE("stiffened reconstruction: stiffness 0 is the plain solve, an integrable field is reproduced at any",
          "[reconstruction]") {
    const TriangleMesh bar = test::box(3, 0.3, 0.3, 30, 3, 3);
    const Positions bent = bend(bar.vertices, 1.9, 0.2, 1.0);
    const DeformationGradients operators(bar.vertices, bar.faces);
    const Features q = operators.features(bent, StretchRepresentation::Log);
    const Matrix3dList j = operators.gradientsFromFeatures(q, StretchRepresentation::Log);
    const PoseReconstructor plain(bar.vertices, bar.faces);
    const StiffenedReconstruction stiffened(plain);
    const double diag = diagonal(bar.vertices);
    const Positions reference = plain.fromGradients(j, bar.vertices);
    CHECK((stiffened.solve(j, q, 0.0, 0.01, bar.vertices) - reference).cwiseAbs().maxCoeff() < 1e-9 * diag);
    // The gradients of a real mesh have no residual to move: the same bent bar at any stiffness.
    for (double s : {10.0, 100.0, 1000.0}) {
        INFO("stiffness " << s);
        CHECK((stiffened.solve(j, q, s, 0.01, bar.vertices) - reference).cwiseAbs().maxCoeff() < 1e-6 * diag);
    }
    // The plain solve's result is the bent bar (up to the translation both put on the centroid).
    Positions centred = bent;
    centred.rowwise() += bar.vertices.colwise().mean() - bent.colwise().mean();
    CHECK((reference - centred).cwiseAbs().maxCoeff() < 1e-6 * diag);
}

TEST_CASE("stiffened reconstruction: the residual of a blend stays where it deforms", "[reconstruction]") {
    // Only the band 0.9 < x < 1.2 is bent; the right side keeps q = 0 though the band turned it:
    // no mesh has these gradients, as no mesh has a linear blend of a bent joint's. The plain solve
    // spreads the residual into both sides; stiff undeformed triangles keep the sides rigid.
    const TriangleMesh bar = test::box(3, 0.3, 0.3, 30, 3, 3);
    const DeformationGradients operators(bar.vertices, bar.faces);
    Features q = operators.features(bend(bar.vertices, 0.9, 0.3, 0.6), StretchRepresentation::Log);
    for (Eigen::Index t = 0; t < bar.faces.rows(); ++t) {
        double x = 0;
        for (int k = 0; k < 3; ++k) x += bar.vertices(bar.faces(t, k), 0) / 3;
        if (x > 1.2) q.row(t).setZero();
    }
    const Matrix3dList j = operators.gradientsFromFeatures(q, StretchRepresentation::Log);
    const PoseReconstructor plain(bar.vertices, bar.faces);
    const StiffenedReconstruction stiffened(plain);
    std::vector<int> left, right;
    for (Eigen::Index v = 0; v < bar.vertices.rows(); ++v) {
        if (bar.vertices(v, 0) < 0.85) left.push_back(static_cast<int>(v));
        if (bar.vertices(v, 0) > 1.25) right.push_back(static_cast<int>(v));
    }
    const double diag = diagonal(bar.vertices);
    const Positions loose = plain.fromGradients(j, bar.vertices);
    const Positions stiff = stiffened.solve(j, q, 100.0, 0.01, bar.vertices);
    const double looseLeft = shapeChange(loose, bar.vertices, left), looseRight = shapeChange(loose, bar.vertices, right);
    const double stiffLeft = shapeChange(stiff, bar.vertices, left), stiffRight = shapeChange(stiff, bar.vertices, right);
    INFO("sides deformed by " << looseLeft / diag << " / " << looseRight / diag << " of the diagonal (plain), "
                              << stiffLeft / diag << " / " << stiffRight / diag << " (stiffened)");
    CHECK(std::max(looseLeft, looseRight) > 2e-3 * diag);  // there is a residual to move
    CHECK(stiffLeft < 0.1 * looseLeft);
    CHECK(stiffRight < 0.1 * looseRight);
    // The band still bends: the sides move apart as much as in the plain solve.
    auto apart = [&](const Positions& pose) {
        Eigen::RowVector3d l = Eigen::RowVector3d::Zero(), r = Eigen::RowVector3d::Zero();
        for (int v : left) l += (pose.row(v) - bar.vertices.row(v)) / static_cast<double>(left.size());
        for (int v : right) r += (pose.row(v) - bar.vertices.row(v)) / static_cast<double>(right.size());
        return (r - l).norm();
    };
    INFO("sides apart by " << apart(loose) / diag << " (plain), " << apart(stiff) / diag << " (stiffened)");
    CHECK(apart(loose) > 0.01 * diag);
    CHECK(std::abs(apart(stiff) - apart(loose)) < 0.2 * apart(loose));
}
