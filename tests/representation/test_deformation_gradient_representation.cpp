// Deformation gradients as a representation (representation/representation.h, Method::
// DeformationGradient): 9 numbers per triangle, the reference is zero, a rigid rotation is its
// log in every triangle, triangle geodesics for the supports, edge-sharing triangles adjacent.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/rotation.h"
#include "sparsedg/representation/representation.h"
#include "../support.h"

using namespace sdg;

namespace {

const Representation& dg() { return representationOf(Method::DeformationGradient); }

Eigen::Vector3d centroidDirection(const TriangleMesh& m, int t) {
    const Eigen::RowVector3d c = m.vertices.row(m.faces(t, 0)) + m.vertices.row(m.faces(t, 1)) + m.vertices.row(m.faces(t, 2));
    return c.transpose().normalized();
}

}  // namespace

TEST_CASE("deformation gradients: 9 numbers per triangle, rotations that are local", "[representation][dg]") {
    const TriangleMesh sphere = test::icosphere(1);
    CHECK(dg().method() == Method::DeformationGradient);
    CHECK(dg().blockSize() == 9);
    CHECK(dg().elementsAreTriangles());
    CHECK(dg().elementCount(sphere.vertices, sphere.faces) == sphere.faces.rows());
    CHECK(dg().hasRotations());
    CHECK(dg().localUnderRotation());
    CHECK_FALSE(dg().posesAreDisplacements());
    CHECK(dg().automaticConstraint() == WeightConstraint::Signed);
}

TEST_CASE("deformation-gradient features: zero for the reference, a rigid rotation's log in every triangle",
          "[representation][dg]") {
    const TriangleMesh sphere = test::icosphere(2);
    const Eigen::Index T = sphere.faces.rows();
    const Eigen::Matrix3d r = Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
    // Rotated and translated: the translation is invisible to gradients.
    const Positions rotated = (sphere.vertices * r.transpose()).rowwise() + Eigen::RowVector3d(0.3, 2, -1);
    Positions stretched = sphere.vertices;
    stretched.col(2) *= 1.5;
    for (StretchRepresentation stretch : {StretchRepresentation::Linear, StretchRepresentation::Log}) {
        const Eigen::MatrixXd X = dg().features({sphere.vertices, rotated, stretched}, sphere.vertices, sphere.faces, stretch);
        REQUIRE(X.rows() == 3);
        REQUIRE(X.cols() == 9 * T);
        CHECK(X.row(0).cwiseAbs().maxCoeff() < 1e-14);
        const Eigen::Vector3d u = rotationLog(r);
        double rotationError = 0, stretchOfRotation = 0, stretchOfStretch = 0;
        for (Eigen::Index t = 0; t < T; ++t) {
            rotationError = std::max(rotationError, (X.row(1).segment<3>(9 * t).transpose() - u).norm());
            stretchOfRotation = std::max(stretchOfRotation, X.row(1).segment<6>(9 * t + 3).cwiseAbs().maxCoeff());
            stretchOfStretch = std::max(stretchOfStretch, X.row(2).segment<6>(9 * t + 3).cwiseAbs().maxCoeff());
        }
        CHECK(rotationError < 1e-12);
        CHECK(stretchOfRotation < 1e-12);
        CHECK(stretchOfStretch > 0.1);  // scaling z stretches the triangles it crosses
    }
}

TEST_CASE("deformation-gradient features report one step per frame and can be cancelled", "[representation][dg]") {
    const TriangleMesh sphere = test::icosphere(1);
    const std::vector<Positions> frames(4, sphere.vertices);
    int steps = 0;
    dg().features(frames, sphere.vertices, sphere.faces, StretchRepresentation::Linear, [&](const ProgressInfo& info) {
        CHECK(info.stage == "features");
        CHECK(info.total == 4);
        CHECK(info.step == ++steps);
        return true;
    });
    CHECK(steps == 4);
    CHECK_THROWS_AS(dg().features(frames, sphere.vertices, sphere.faces, StretchRepresentation::Linear,
                                  [](const ProgressInfo& info) { return info.step < 2; }),
                    Cancelled);
}

TEST_CASE("deformation-gradient support geometry: 0 at the source triangle, growing with the distance", "[representation][dg]") {
    const TriangleMesh sphere = test::icosphere(3);
    const Eigen::Index T = sphere.faces.rows();
    const auto support = dg().supportGeometry(sphere.vertices, sphere.faces, {});
    for (int source : {0, 700}) {
        const Eigen::VectorXd& d = support->distancesFrom(source);
        REQUIRE(d.size() == T);
        CHECK(d(source) == 0.0);
        // Every triangle within a quarter circle is nearer than every one beyond three quarters.
        double nearMax = 0, farMin = INFINITY;
        for (Eigen::Index t = 0; t < T; ++t) {
            const double angle = std::acos(std::clamp(centroidDirection(sphere, source).dot(centroidDirection(sphere, static_cast<int>(t))), -1.0, 1.0));
            if (t != source) CHECK(d(t) > 0);
            if (angle < M_PI / 4) nearMax = std::max(nearMax, d(t));
            if (angle > 3 * M_PI / 4) farMin = std::min(farMin, d(t));
        }
        CHECK(nearMax < farMin);
        CHECK(d.maxCoeff() == Approx(M_PI).epsilon(0.05));  // the unit sphere's antipode
    }
}

TEST_CASE("deformation-gradient adjacency: each triangle's edge neighbours", "[representation][dg]") {
    const TriangleMesh sphere = test::icosphere(1);
    const ElementAdjacency a = dg().adjacency(sphere.faces, static_cast<int>(sphere.vertices.rows()));
    REQUIRE(a.size() == static_cast<size_t>(sphere.faces.rows()));
    for (size_t t = 0; t < a.size(); ++t) {
        CHECK(a[t].size() == 3);  // a closed manifold: three edges, three neighbours
        for (int n : a[t]) {
            int shared = 0;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) shared += sphere.faces(static_cast<Eigen::Index>(t), i) == sphere.faces(n, j);
            CHECK(shared == 2);
        }
    }
}
