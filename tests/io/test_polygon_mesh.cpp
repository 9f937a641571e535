// Polygon meshes (io/polygon_mesh.h): the one triangulation every frame gets.
#include <catch2/catch.hpp>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/polygon_mesh.h"

using namespace sdg;

TEST_CASE("triangulate is a fan from the first vertex", "[polygon_mesh]") {
    Triangles t = triangulate({{0, 1, 2}, {3, 4, 5, 6, 7}});
    Triangles expected(4, 3);
    expected << 0, 1, 2, 3, 4, 5, 3, 5, 6, 3, 6, 7;
    REQUIRE(t == expected);
}

TEST_CASE("triangulate keeps the polygons' order and refuses a polygon of fewer than 3 vertices", "[polygon_mesh]") {
    const Triangles t = triangulate({{5, 6, 7, 8}, {0, 1, 2}});
    REQUIRE(t.rows() == 3);
    CHECK(t.row(2) == Eigen::RowVector3i(0, 1, 2));
    CHECK(triangulate({}).rows() == 0);
    CHECK_THROWS_AS(triangulate({{0, 1, 2}, {3, 4}}), Error);
}
