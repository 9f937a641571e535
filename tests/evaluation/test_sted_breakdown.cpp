// The STED_s breakdown (issue 31): per vertex it averages to STED_s, a local distortion shows up
// only around where it is, and the components and overlaps that move those vertices carry it.
#include <catch2/catch.hpp>

#include "sparsedg/core/errors.h"
#include "sparsedg/evaluation/metrics.h"
#include "sparsedg/evaluation/sted_breakdown.h"
#include "../support.h"

using namespace sdg;
using Catch::Matchers::WithinRel;

namespace {

// A 10 x 10 grid, three frames: the original bends a little (so edges differ from frame to frame),
// the reconstruction equals it except that the vertices with x < 0.25 are stretched along x.
struct Distorted {
    TriangleMesh mesh;
    std::vector<Positions> original, reconstructed;
    std::vector<bool> stretched;
};

Distorted distorted() {
    Distorted d;
    d.mesh = test::grid(1.0, 1.0, 10, 10);
    const Eigen::Index n = d.mesh.vertices.rows();
    d.stretched.resize(n);
    for (int f = 0; f < 3; ++f) {
        Positions o = d.mesh.vertices;
        for (Eigen::Index v = 0; v < n; ++v) o(v, 2) = 0.1 * f * o(v, 0) * o(v, 0);
        Positions r = o;
        for (Eigen::Index v = 0; v < n; ++v) {
            d.stretched[v] = o(v, 0) < 0.25;
            // Each vertex of the region moved by its own amount: edges change length unevenly.
            if (d.stretched[v]) r(v, 0) += 0.02 * (1 + f) * static_cast<double>(v % 3);
        }
        d.original.push_back(o);
        d.reconstructed.push_back(r);
    }
    return d;
}

}  // namespace

TEST_CASE("STED_s per vertex averages to STED_s and per frame to it as well", "[sted_breakdown]") {
    const Distorted d = distorted();
    const StedResult whole = sted(d.original, d.reconstructed, d.mesh.faces);
    const StedBreakdown b = stedBreakdown(d.original, d.reconstructed, d.mesh.faces, {});
    REQUIRE(whole.spatial > 0.01);
    CHECK_THAT(b.perVertex.mean(), WithinRel(whole.spatial, 1e-12));
    double frames = 0;
    for (double s : b.perFrame) frames += s;
    CHECK_THAT(frames / 3.0, WithinRel(whole.spatial, 1e-12));
    CHECK(b.componentMean.empty());
    CHECK(b.overlapVertices.empty());
    // A later frame is stretched more.
    CHECK(b.perFrame[2] > b.perFrame[0]);
}

TEST_CASE("a local distortion is carried by the component that moves it and by no other", "[sted_breakdown]") {
    const Distorted d = distorted();
    const Eigen::Index n = d.mesh.vertices.rows();
    // Component 0 moves the stretched region and its neighbours' neighbours (x < 0.45); component
    // 1 the far side (x > 0.6); component 2 everything.
    std::vector<std::vector<bool>> moving(3, std::vector<bool>(n));
    for (Eigen::Index v = 0; v < n; ++v) {
        const double x = d.mesh.vertices(v, 0);
        moving[0][v] = x < 0.45;
        moving[1][v] = x > 0.6;
        moving[2][v] = true;
    }
    const StedBreakdown b = stedBreakdown(d.original, d.reconstructed, d.mesh.faces, moving);
    // Vertices two rings or more away from the stretched region have an undistorted ring.
    for (Eigen::Index v = 0; v < n; ++v)
        if (d.mesh.vertices(v, 0) > 0.45) CHECK(b.perVertex(v) == 0.0);
    CHECK_THAT(b.componentShare[0], WithinRel(1.0, 1e-12));
    CHECK(b.componentShare[1] == 0.0);
    CHECK(b.componentMean[1] == 0.0);
    CHECK_THAT(b.componentShare[2], WithinRel(1.0, 1e-12));
    CHECK(b.componentMean[0] > b.componentMean[2]);
    CHECK_THAT(b.componentMoving[2], WithinRel(1.0, 1e-12));
    // Every vertex is moved by one (x in [0.45, 0.6]) or two components.
    CHECK(b.overlapVertices[0] == 0.0);
    CHECK_THAT(b.overlapVertices[1] + b.overlapVertices[2], WithinRel(1.0, 1e-12));
    CHECK(b.overlapMean[1] == 0.0);  // the middle band is far from the stretch
    CHECK(b.overlapMean[2] > 0.0);
}

TEST_CASE("a component's moving set of the wrong size is an error naming it", "[sted_breakdown]") {
    const Distorted d = distorted();
    const std::vector<std::vector<bool>> moving = {std::vector<bool>(d.mesh.vertices.rows()), std::vector<bool>(3)};
    CHECK_THROWS_WITH(stedBreakdown(d.original, d.reconstructed, d.mesh.faces, moving),
                      Catch::Contains("component 1 has 3 vertices"));
}
