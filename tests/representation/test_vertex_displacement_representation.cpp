// Vertex displacements as a representation (representation/representation.h, Method::Vertex):
// 3 numbers per vertex, the displacement from the reference, vertex geodesics for the supports,
// edge-joined vertices adjacent.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sparsedg/representation/representation.h"
#include "../support.h"

using namespace sdg;

namespace {

const Representation& vertex() { return representationOf(Method::Vertex); }

}  // namespace

TEST_CASE("vertex displacements: 3 numbers per vertex, poses that are displacements", "[representation][vertex]") {
    const TriangleMesh sphere = test::icosphere(1);
    CHECK(vertex().method() == Method::Vertex);
    CHECK(vertex().blockSize() == 3);
    CHECK_FALSE(vertex().elementsAreTriangles());
    CHECK(vertex().elementCount(sphere.vertices, sphere.faces) == sphere.vertices.rows());
    CHECK_FALSE(vertex().hasRotations());
    CHECK_FALSE(vertex().localUnderRotation());
    CHECK(vertex().posesAreDisplacements());
    CHECK(vertex().automaticConstraint() == WeightConstraint::NonNegative);
}

TEST_CASE("vertex features are each frame's displacement from the reference, vertex by vertex", "[representation][vertex]") {
    const TriangleMesh sphere = test::icosphere(2);
    const Eigen::Index V = sphere.vertices.rows();
    Positions moved = sphere.vertices;
    moved.row(5) += Eigen::RowVector3d(0.1, -0.2, 0.3);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Positions rotated = sphere.vertices * r.transpose();
    const Eigen::MatrixXd X =
        vertex().features({sphere.vertices, moved, rotated}, sphere.vertices, sphere.faces, StretchRepresentation::Linear);
    REQUIRE(X.rows() == 3);
    REQUIRE(X.cols() == 3 * V);
    CHECK(X.row(0).isZero(0.0));
    for (Eigen::Index v = 0; v < V; ++v) {
        INFO("vertex " << v);
        CHECK(X.row(1).segment<3>(3 * v) == (moved.row(v) - sphere.vertices.row(v)));
        CHECK(X.row(2).segment<3>(3 * v) == (rotated.row(v) - sphere.vertices.row(v)));
    }
    // The stretch representation is a deformation-gradient option: vertex features ignore it.
    CHECK(vertex().features({moved}, sphere.vertices, sphere.faces, StretchRepresentation::Log) == X.row(1));
}

TEST_CASE("vertex support geometry: 0 at the source vertex, growing with the distance", "[representation][vertex]") {
    const TriangleMesh sphere = test::icosphere(3);
    const Eigen::Index V = sphere.vertices.rows();
    const auto support = vertex().supportGeometry(sphere.vertices, sphere.faces, {});
    for (int source : {0, 400}) {
        const Eigen::VectorXd& d = support->distancesFrom(source);
        REQUIRE(d.size() == V);
        CHECK(d(source) == 0.0);
        double nearMax = 0, farMin = INFINITY;
        for (Eigen::Index v = 0; v < V; ++v) {
            const double angle = std::acos(std::clamp(sphere.vertices.row(source).normalized().dot(sphere.vertices.row(v).normalized()), -1.0, 1.0));
            if (v != source) CHECK(d(v) > 0);
            if (angle < M_PI / 4) nearMax = std::max(nearMax, d(v));
            if (angle > 3 * M_PI / 4) farMin = std::min(farMin, d(v));
        }
        CHECK(nearMax < farMin);
        CHECK(d.maxCoeff() == Approx(M_PI).epsilon(0.05));  // the unit sphere's antipode
    }
}

TEST_CASE("vertex adjacency: the vertices an edge joins", "[representation][vertex]") {
    const TriangleMesh sphere = test::icosphere(1);  // 42 vertices: 12 of valence 5, 30 of valence 6
    const int V = static_cast<int>(sphere.vertices.rows());
    const ElementAdjacency a = vertex().adjacency(sphere.faces, V);
    REQUIRE(a.size() == static_cast<size_t>(V));
    size_t valenceFive = 0, links = 0;
    for (int v = 0; v < V; ++v) {
        valenceFive += a[v].size() == 5;
        links += a[v].size();
        for (int n : a[v]) {
            CHECK(n != v);
            CHECK(std::find(a[n].begin(), a[n].end(), v) != a[n].end());  // symmetric
        }
    }
    CHECK(valenceFive == 12);
    CHECK(links == 2 * 120);  // each of the 120 edges twice
}
