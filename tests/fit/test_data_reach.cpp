// DataReach: a drag's reach from what the components that move the vertex move (known answers
// on a sphere with one component confined to a cap).
#include <catch2/catch.hpp>
#include <cmath>

#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/data_reach.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

TEST_CASE("a drag reaches as far as the components that move its vertex move", "[datareach]") {
    // A unit icosphere; component 0 stretches the triangles within 0.6 rad of vertex 0 (a cap),
    // component 1 those within 0.3 rad of `other`, the vertex farthest from it (a smaller cap). A
    // vertex on the equator between them moves with nothing.
    const TriangleMesh sphere = test::icosphere(3);
    Decomposition d;
    d.settings.method = Method::DeformationGradient;
    d.faces = sphere.faces;
    d.reference = sphere.vertices;
    const int T = static_cast<int>(d.faces.rows()), V = static_cast<int>(d.reference.rows());
    const Eigen::RowVector3d pole = d.reference.row(0).normalized();
    int other = 0, equator = 0;
    for (int v = 0; v < V; ++v) {
        if (d.reference.row(v).normalized().dot(pole) < d.reference.row(other).normalized().dot(pole)) other = v;
        if (std::abs(d.reference.row(v).normalized().dot(pole)) < std::abs(d.reference.row(equator).normalized().dot(pole))) equator = v;
    }
    const Eigen::RowVector3d antipode = d.reference.row(other).normalized();
    d.solution.components = Eigen::MatrixXd::Zero(2, 9 * T);
    for (int f = 0; f < T; ++f) {
        const Eigen::RowVector3d c = ((d.reference.row(d.faces(f, 0)) + d.reference.row(d.faces(f, 1)) + d.reference.row(d.faces(f, 2))) / 3.0).normalized();
        if (std::acos(std::min(1.0, c.dot(pole))) < 0.6) d.solution.components(0, 9 * f + 3) = 0.5;
        if (std::acos(std::min(1.0, c.dot(antipode))) < 0.3) d.solution.components(1, 9 * f + 4) = 0.5;
    }
    d.solution.weights = Eigen::MatrixXd::Identity(2, 2);
    const PoseModel model(d);
    const DataReach reach(model);
    const double diagonal = (d.reference.colwise().maxCoeff() - d.reference.colwise().minCoeff()).norm();
    CHECK(reach.components(0) == std::vector<int>{0});
    CHECK(reach.components(other) == std::vector<int>{1});
    CHECK(reach.components(equator).empty());
    CHECK(std::isnan(reach.radius(equator)));
    // The cap's geodesic radius on the unit sphere is its angle; what the stretch moves stays
    // near the cap (the undeformed triangles are stiff in the edited pose).
    const double big = reach.radius(0) * diagonal, small = reach.radius(other) * diagonal;
    INFO("reach at the pole " << big << ", at the antipode " << small);
    CHECK(big > 0.6 * 0.6);
    CHECK(big < 1.4 * 0.6);
    CHECK(small > 0);  // a stretch of a few triangles moves less than its whole cap by a tenth of its peak
    CHECK(small < 1.4 * 0.3);
    CHECK(small < 0.5 * big);
    CHECK_THROWS_AS(reach.radius(V), ParameterError);
}
