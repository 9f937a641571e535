// How much of a component's motion is rigid (evaluation/component_rigidity.h): planted vertex
// components, one a rigid rotation of the whole mesh, one a local bend of one end.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "sparsedg/evaluation/component_rigidity.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

TEST_CASE("component rigidity: a planted rotation is rigid, a planted local bend is not, and its core is where it is", "[evaluation]") {
    const MeshSequence tube = test::articulatedTube(8, 16, 20);
    DecompositionSettings settings;
    settings.method = Method::Vertex;
    settings.solver.components = 3;
    settings.solver.iterations = 3;
    Decomposition d = decomposePrepared(prepareSequence(tube, settings), settings);
    const Positions& x = d.reference;  // normalised units, the components' space
    const int V = static_cast<int>(x.rows());
    const Eigen::RowVector3d centre = x.colwise().mean();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    // The tube's long axis and where along it each vertex lies (0 .. 1).
    Eigen::Index axis = 0;
    (x.colwise().maxCoeff() - x.colwise().minCoeff()).maxCoeff(&axis);
    const double low = x.col(axis).minCoeff(), high = x.col(axis).maxCoeff();
    int bent = 0;
    Eigen::MatrixXd& C = d.solution.components;
    C.setZero();
    for (int v = 0; v < V; ++v) {
        const Eigen::RowVector3d p = x.row(v);
        C.row(0).segment<3>(3 * v) = (p - centre) * R.transpose() + centre - p;
        // A bend of the last fifth, growing with the square of the distance into it.
        const double s = std::max(0.0, ((p(axis) - low) / (high - low) - 0.8) / 0.2);
        if (s > 0) ++bent;
        C(1, 3 * v + (axis + 1) % 3) = 0.2 * s * s;
        C(2, 3 * v + axis) = 0.001 * (p(axis) - low);  // below 1% of the diagonal: moves nothing
    }
    const PoseModel model(d);
    const LocalityMeasures locality = measureLocality(model);
    const ComponentRigidity r = measureComponentRigidity(model);
    REQUIRE(r.nearRigidTriangles.size() == 3);
    for (int k = 0; k < 3; ++k) {
        CHECK(r.movingShare[k] == locality.movingShare[k]);
        CHECK(r.support1pct[k] == locality.support1pct[k]);
    }
    // The rotation moves nearly every vertex, all of it rigidly.
    CHECK(locality.movingShare[0] > 0.9);
    CHECK(r.nearRigidTriangles[0] > 0.999);
    CHECK(r.oneRigidExplained[0] > 1 - 1e-9);
    CHECK(r.partsExplained[0] > 1 - 1e-9);
    CHECK(r.movingBeyondRigid[0] == 0);
    // The bend moves its end and deforms it: no rigid motion of the whole mesh takes it out.
    CHECK(locality.movingShare[1] > 0.05);
    CHECK(locality.movingShare[1] <= double(bent) / V);
    CHECK(r.oneRigidExplained[1] < 0.9);
    CHECK(r.partsExplained[1] < 0.5);
    CHECK(r.movingBeyondRigid[1] > 0);
    CHECK(r.movingBeyondRigid[1] <= locality.movingShare[1]);
    // Its core lies inside the bent end, and cut to it the bend still moves most of what it moved.
    CHECK(r.coreElements[1] <= double(bent) / V);
    CHECK(r.coreElements[1] > 0);
    CHECK(r.coreMoving[1] <= locality.movingShare[1] + 1e-12);
    CHECK(r.coreMoving[1] > 0.5 * locality.movingShare[1]);
    // A component that moves nothing has nothing to explain.
    CHECK(locality.movingShare[2] == 0);
    CHECK(r.oneRigidExplained[2] == 0);
    CHECK(r.movingBeyondRigid[2] == 0);
}

TEST_CASE("component rigidity of deformation-gradient components: one value per component, shares in [0, 1]", "[evaluation]") {
    const MeshSequence tube = test::articulatedTube(10, 16, 20);
    DecompositionSettings settings;
    settings.solver.components = 3;
    settings.solver.iterations = 5;
    const Decomposition d = decomposePrepared(prepareSequence(tube, settings), settings);
    const PoseModel model(d);
    const ComponentRigidity r = measureComponentRigidity(model);
    REQUIRE(r.coreMoving.size() == 3);
    for (size_t k = 0; k < 3; ++k)
        for (double share : {r.nearRigidTriangles[k], r.partsExplained[k], r.oneRigidExplained[k], r.movingBeyondRigid[k],
                             r.coreElements[k], r.coreMoving[k]}) {
            CHECK(share >= -1e-12);
            CHECK(share <= 1 + 1e-12);
        }
    // The tube bends at a joint: the bend is not one rigid motion of the whole mesh.
    double largest = 0;
    for (double m : r.movingBeyondRigid) largest = std::max(largest, m);
    CHECK(largest > 0);
}
