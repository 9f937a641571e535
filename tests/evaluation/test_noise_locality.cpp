// Locality above the noise floor (evaluation/noise_locality.h), issue 31: hand-made components
// whose counts above a given floor can be counted by hand.
#include <catch2/catch.hpp>

#include "../support.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/evaluation/noise_locality.h"
#include "sparsedg/pose/pose_model.h"

using namespace sdg;

TEST_CASE("locality above the noise floor counts what rises above it", "[noise]") {
    const TriangleMesh mesh = test::grid(1.0, 1.0, 10, 10);  // 121 vertices, diagonal sqrt(2)
    Decomposition d;
    d.settings.method = Method::Vertex;
    d.faces = mesh.faces;
    d.reference = mesh.vertices;
    d.frameNames = {"frame0"};
    d.solution.weights = Eigen::MatrixXd::Zero(1, 2);
    d.solution.components = Eigen::MatrixXd::Zero(2, 3 * 121);
    // Component 0: vertices 0..4 moved by 1, 5..24 by 0.05 (above 1% of the diagonal, 0.0141,
    // and of the peak); component 1 stays zero.
    for (int v = 0; v < 25; ++v) d.solution.components(0, 3 * v + 2) = v < 5 ? 1.0 : 0.05;
    const PoseModel model(d);

    NoiseFloor floor;
    floor.noise = Eigen::VectorXd::Constant(121, 0.1);
    floor.motion = Eigen::VectorXd::Constant(121, 1.0);
    floor.motion(4) = 0.2;  // below 3 floors: vertex 4 is still in the data
    const NoiseLocality n = measureLocalityAboveNoise(model, floor, floor);
    const LocalityMeasures plain = measureLocality(model);
    CHECK(plain.support1pct[0] == Approx(25.0 / 121));
    CHECK(plain.movingShare[0] == Approx(25.0 / 121));
    CHECK(n.support1pct[0] == Approx(5.0 / 121));
    CHECK(n.movingShare[0] == Approx(5.0 / 121));
    CHECK(n.belowNoise[0] == Approx(20.0 / 25));
    CHECK(n.onSlivers[0] == 0.0);
    CHECK(n.onStill[0] == Approx(1.0 / 25));
    CHECK(n.onMoving[0] == Approx(4.0 / 25));
    CHECK(n.support1pct[1] == 0.0);
    CHECK(n.belowNoise[1] == 0.0);
    CHECK(n.meanMovingShare == Approx(5.0 / 121));  // over the live component only

    // No floor: the plain 1% measures.
    const NoiseLocality none = measureLocalityAboveNoise(model, NoiseFloor(), NoiseFloor());
    CHECK(none.support1pct[0] == Approx(plain.support1pct[0]));
    CHECK(none.movingShare[0] == Approx(plain.movingShare[0]));
    CHECK(none.meanMovingShare == Approx(plain.meanMovingShare));
}
