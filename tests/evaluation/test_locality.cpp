// Locality measures (support, support_1pct, moving_share, dead) on hand-made decompositions whose
// answers can be counted by hand.
#include <catch2/catch.hpp>

#include <cmath>

#include "sparsedg/evaluation/locality.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

namespace {

// A decomposition of the 11 x 11 grid on [0,1]^2 (121 vertices, 200 triangles) with K zero
// components, identity normalisation, one frame of zero weights.
Decomposition gridDecomposition(Method method, int K) {
    const TriangleMesh mesh = test::grid(1.0, 1.0, 10, 10);
    Decomposition d;
    d.settings.method = method;
    d.faces = mesh.faces;
    d.reference = mesh.vertices;
    d.frameNames = {"frame0"};
    d.solution.weights = Eigen::MatrixXd::Zero(1, K);
    d.solution.components = Eigen::MatrixXd::Zero(K, d.blockSize() * d.elementCount());
    return d;
}

// Sets component k's displacement of vertex v to (0, 0, dz) (vertex method).
void displace(Decomposition& d, int k, int v, double dz) { d.solution.components(k, 3 * v + 2) = dz; }

}  // namespace

TEST_CASE("vertex components: support counts non-zero vertices, support_1pct those at 1% of the peak", "[locality]") {
    Decomposition d = gridDecomposition(Method::Vertex, 3);
    // Component 0: five displaced vertices, peak 1; 0.01 is exactly 1% (counts), 0.005 does not.
    const double heights[] = {1.0, 0.5, 0.02, 0.01, 0.005};
    for (int i = 0; i < 5; ++i) displace(d, 0, 10 * i + 3, heights[i]);
    // Component 1 stays zero. Component 2: every vertex moved by 0.001 (non-zero everywhere).
    for (int v = 0; v < 121; ++v) displace(d, 2, v, 0.001);

    CHECK(d.supportShare(0) == Approx(5.0 / 121));
    CHECK(supportAbove(d, 0) == Approx(4.0 / 121));
    CHECK(supportAbove(d, 0, 0.6) == Approx(1.0 / 121));
    CHECK(supportAbove(d, 1) == 0.0);
    CHECK(supportAbove(d, 2) == Approx(1.0));

    const PoseModel model(d);
    CHECK(restDiagonal(model) == Approx(std::sqrt(2.0)));
    const Eigen::VectorXd moved = componentDisplacement(model, 0);
    CHECK(moved(3) == Approx(1.0));
    CHECK(moved(13) == Approx(0.5));
    CHECK(moved(0) == 0.0);

    // Threshold 1% of sqrt(2) = 0.01414: 1, 0.5 and 0.02 move; components 1 and 2 are dead
    // (component 2 is non-zero everywhere but moves nothing visibly).
    const LocalityMeasures m = measureLocality(model);
    REQUIRE(m.movingShare.size() == 3);
    CHECK(m.movingShare[0] == Approx(3.0 / 121));
    CHECK_FALSE(m.dead[0]);
    CHECK(m.dead[1]);
    CHECK(m.dead[2]);
    CHECK(m.deadCount == 2);
    CHECK(m.meanMovingShare == Approx(3.0 / 121));  // the live component only
    CHECK(m.support[2] == Approx(1.0));
    CHECK(m.meanSupport == Approx((5.0 / 121 + 0 + 1) / 3));
    CHECK(m.meanSupport1pct == Approx((4.0 / 121 + 0 + 1) / 3));
    CHECK(m.peakDisplacement[0] == Approx(1.0 / std::sqrt(2.0)));

    SECTION("the moving share does not depend on the input units") {
        // The same decomposition for an input 40 times larger and elsewhere.
        d.normalization.scale = 40.0;
        d.normalization.offset << 5, -7, 3;
        const PoseModel scaled(d);
        CHECK(restDiagonal(scaled) == Approx(40.0 * std::sqrt(2.0)));
        const LocalityMeasures s = measureLocality(scaled);
        CHECK(s.movingShare[0] == Approx(3.0 / 121));
        CHECK(s.deadCount == 2);
    }
}

TEST_CASE("all components dead: no moving share to average", "[locality]") {
    const Decomposition d = gridDecomposition(Method::Vertex, 2);
    const LocalityMeasures m = measureLocality(PoseModel(d));
    CHECK(m.deadCount == 2);
    CHECK(std::isnan(m.meanMovingShare));
    CHECK(m.meanSupport == 0.0);
}

TEST_CASE("a deformation-gradient component that scales every triangle moves the vertices far from the centroid", "[locality]") {
    // log P = s (I - n n^T) on every triangle: the grid grows by e^s about its centroid (the
    // reference placement keeps the centroid), so vertex i moves by (e^s - 1) |x_i - c|.
    Decomposition d = gridDecomposition(Method::DeformationGradient, 3);
    d.settings.stretch = StretchRepresentation::Log;  // the closed forms below are log P's
    auto scale = [&](int k, int t, double value) {
        d.solution.components(k, 9 * t + 3) = value;  // p1 = (log P)_xx
        d.solution.components(k, 9 * t + 4) = value;  // p2 = (log P)_yy
    };
    const double s = 0.05;
    for (int t = 0; t < d.elementCount(); ++t) scale(0, t, s);
    // Component 1: s on the triangles of the first row, s / 200 elsewhere (non-zero everywhere,
    // at 1% of the peak on the first row only).
    for (int t = 0; t < d.elementCount(); ++t) scale(1, t, t < 20 ? s : s / 200);
    // Component 2: a uniform scale too weak to move any vertex by 1% of the diagonal:
    // (e^0.015 - 1) sqrt(0.5) = 0.0107 < 0.01 sqrt(2), although it is at its peak everywhere.
    for (int t = 0; t < d.elementCount(); ++t) scale(2, t, 0.015);
    CHECK(d.supportShare(0) == Approx(1.0));
    CHECK(supportAbove(d, 0) == Approx(1.0));
    CHECK(d.supportShare(1) == Approx(1.0));
    CHECK(supportAbove(d, 1) == Approx(20.0 / 200));
    CHECK(supportAbove(d, 2) == Approx(1.0));

    const PoseModel model(d);
    const double threshold = kLocalityFraction * std::sqrt(2.0);
    const Eigen::RowVector3d centroid = d.reference.colwise().mean();
    int expected = 0;
    for (int v = 0; v < 121; ++v) {
        const double r = (d.reference.row(v) - centroid).norm();
        if ((std::exp(s) - 1) * r > threshold) ++expected;
    }
    REQUIRE(expected > 20);
    REQUIRE(expected < 121);
    const Eigen::VectorXd moved = componentDisplacement(model, 0);
    CHECK(moved(0) == Approx((std::exp(s) - 1) * std::sqrt(0.5)).epsilon(1e-9));
    const LocalityMeasures m = measureLocality(model);
    CHECK(m.movingShare[0] == Approx(static_cast<double>(expected) / 121));
    CHECK_FALSE(m.dead[0]);
    CHECK(m.peakDisplacement[2] == Approx((std::exp(0.015) - 1) * 0.5).epsilon(1e-9));  // sqrt(0.5) / sqrt(2)
    CHECK(m.dead[2]);
    CHECK(m.movingShare[2] == 0.0);
}

TEST_CASE("a component index out of range is a parameter error", "[locality]") {
    const Decomposition d = gridDecomposition(Method::Vertex, 2);
    const PoseModel model(d);
    CHECK_THROWS_AS(componentDisplacement(model, 2), ParameterError);
}
