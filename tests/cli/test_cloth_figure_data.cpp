// data/cloth-figure (data/cloth-figure/SOURCE.md): the counts its SOURCE.md states, as `sparsedg
// info` reports them and as the loader reads them; one closed, connected, manifold surface; and
// a skirt that swings off the body and stays on the figure (a rigid or exploded skirt fails).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "sparsedg/geometry/mesh_validation.h"
#include "../support.h"

using namespace sdg;

TEST_CASE("data/cloth-figure: 120 frames of one closed connected surface, as its SOURCE.md states", "[data]") {
    std::string out;
    REQUIRE(test::runCli("info '" + test::dataPath("cloth-figure/cloth-figure.h5") + "'", &out) == 0);
    CHECK_THAT(out, Catch::Contains("frames        120,"));
    CHECK_THAT(out, Catch::Contains("mesh          2890 vertices, 5776 triangles"));
    CHECK_THAT(out, Catch::Contains("noisy, as captures can be"));  // the planted noise (issue 31)

    const MeshSequence& cloth = test::dataSequence("cloth-figure");
    REQUIRE(cloth.frameCount() == 120);
    REQUIRE(cloth.vertexCount() == 2890);
    REQUIRE(cloth.faces.rows() == 5776);
    CHECK_NOTHROW(validateReferenceMesh({cloth.frames[0], cloth.faces}, "cloth-figure"));
    int components = 0;
    vertexComponents(cloth.faces, cloth.vertexCount(), &components);
    CHECK(components == 1);
    CHECK(boundaryEdgeCount(cloth.faces) == 0);

    // Y up, metres: the figure is 1.72 m tall standing, 1.66 m at least with a knee bent.
    for (const Positions& frame : cloth.frames) {
        const double height = frame.col(1).maxCoeff() - frame.col(1).minCoeff();
        REQUIRE(height > 1.62);
        REQUIRE(height < 1.78);
    }
    // The hem's centre (vertices 1321-1364, the outer layer's last ring) against the waist's
    // (661-704): 52-53 cm below it in every frame, right under it in frame 0, up to 7.3 cm off
    // sideways when the walk starts.
    double widest = 0.0;
    for (const Positions& frame : cloth.frames) {
        const Eigen::RowVector3d hem = frame.middleRows(1321, 44).colwise().mean();
        const Eigen::RowVector3d waist = frame.middleRows(661, 44).colwise().mean();
        widest = std::max(widest, std::hypot(hem.x() - waist.x(), hem.z() - waist.z()));
        const double drop = waist.y() - hem.y();
        REQUIRE(drop > 0.49);
        REQUIRE(drop < 0.56);
    }
    CHECK(widest > 0.05);
    CHECK(widest < 0.15);
}
