// The clamped cotangent Laplacian (geometry/cotangent_laplacian.h): known weights of a right and an
// obtuse triangle, symmetric weights in ascending order, masses that add up to the area, the
// same weights as ARAP's, and a triangle naming its bad vertex.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "../support.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/arap.h"
#include "sparsedg/geometry/cotangent_laplacian.h"

using namespace sdg;

namespace {

double weightOf(const CotangentLaplacian& l, int i, int j) {
    for (const CotangentNeighbour& n : l.neighbours[static_cast<size_t>(i)])
        if (n.vertex == j) return n.weight;
    return 0;
}

}  // namespace

TEST_CASE("the clamped cotangent weights of known triangles and their masses", "[cotangent]") {
    // A right isosceles triangle: the legs face 45 degree angles (cot 1, half each), the
    // hypotenuse the right angle (cot 0).
    Positions x(3, 3);
    x << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    Triangles f(1, 3);
    f << 0, 1, 2;
    const CotangentLaplacian right = clampedCotangentLaplacian(x, f);
    CHECK(weightOf(right, 0, 1) == Approx(0.5).epsilon(1e-12));
    CHECK(weightOf(right, 0, 2) == Approx(0.5).epsilon(1e-12));
    CHECK(weightOf(right, 1, 2) == 0.0);
    CHECK(right.neighbours[1].size() == 1);  // a zero weight is no neighbour
    CHECK(right.mass.sum() == Approx(0.5).epsilon(1e-12));
    CHECK(right.mass(0) == Approx(0.5 / 3).epsilon(1e-12));
    // An obtuse triangle: the 120 degree angle's cotangent (-0.577) is clamped to 0.
    x << 0, 0, 0, 1, 0, 0, -0.5, std::sqrt(3.0) / 2, 0;
    const CotangentLaplacian obtuse = clampedCotangentLaplacian(x, f);
    CHECK(weightOf(obtuse, 1, 2) == 0.0);
    CHECK(weightOf(obtuse, 0, 1) == Approx(0.5 / std::tan(M_PI / 6)).epsilon(1e-12));
}

TEST_CASE("the cotangent weights are symmetric, ascending and ARAP's", "[cotangent]") {
    const TriangleMesh sphere = test::icosphere(2);
    const CotangentLaplacian l = clampedCotangentLaplacian(sphere.vertices, sphere.faces);
    const ArapDeformer arap(sphere.vertices, sphere.faces, {0});
    double area = 0;
    for (Eigen::Index t = 0; t < sphere.faces.rows(); ++t)
        area += 0.5 * (sphere.vertices.row(sphere.faces(t, 1)) - sphere.vertices.row(sphere.faces(t, 0)))
                          .cross(sphere.vertices.row(sphere.faces(t, 2)) - sphere.vertices.row(sphere.faces(t, 0)))
                          .norm();
    CHECK(l.mass.sum() == Approx(area).epsilon(1e-12));
    for (size_t i = 0; i < l.neighbours.size(); ++i) {
        REQUIRE(l.neighbours[i].size() >= 3);
        for (size_t k = 0; k < l.neighbours[i].size(); ++k) {
            const CotangentNeighbour& n = l.neighbours[i][k];
            if (k) CHECK(n.vertex > l.neighbours[i][k - 1].vertex);
            CHECK(n.weight > 0);
            CHECK(weightOf(l, n.vertex, static_cast<int>(i)) == n.weight);
            CHECK(arap.weight(static_cast<int>(i), n.vertex) == n.weight);
        }
    }
}

TEST_CASE("a triangle with a vertex out of range is named", "[cotangent]") {
    Positions x = Positions::Zero(3, 3);
    Triangles f(2, 3);
    f << 0, 1, 2, 0, 2, 3;
    CHECK_THROWS_AS(clampedCotangentLaplacian(x, f), ParameterError);
    CHECK_THROWS_WITH(clampedCotangentLaplacian(x, f), Catch::Contains("triangle 1 has vertex 3"));
}
