// Surface attributes (core/surface.h): consistency with the mesh, polygons of the triangle list,
// slot normals.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/surface.h"

using namespace sdg;

namespace {

// A quad (two triangles, one polygon) and a triangle: 5 vertices, 3 triangles.
TriangleMesh quadAndTriangle() {
    TriangleMesh m;
    m.vertices.resize(5, 3);
    m.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0;
    m.faces.resize(3, 3);
    m.faces << 0, 1, 2, 0, 2, 3, 1, 4, 2;
    return m;
}

// Every attribute filled, consistently.
Surface fullSurface() {
    Surface s;
    s.texcoords.resize(4, 2);
    s.texcoords << 0, 0, 1, 0, 1, 1, 0, 1;
    s.cornerTexcoords.resize(3, 3);
    s.cornerTexcoords << 0, 1, 2, 0, 2, 3, -1, -1, -1;
    s.normalCount = 2;
    s.cornerNormals.resize(3, 3);
    s.cornerNormals << 0, 0, 0, 0, 0, 0, 1, 1, -1;
    s.materials = {"skin", "cloth"};
    s.triangleMaterials = {0, 0, 1};
    s.materialLibraries = {{"a.mtl", "newmtl skin\n", "/models"}};
    s.groupLines = {{0, "o Model"}, {1, "g tail"}, {2, "s off"}};
    s.polygonSizes = {4, 3};
    s.sourceVertices = {0, 1, 2, 3, 4, -1};
    return s;
}

}  // namespace

TEST_CASE("a consistent surface, and an empty one, have no inconsistency", "[surface]") {
    const TriangleMesh m = quadAndTriangle();
    CHECK(surfaceInconsistency(fullSurface(), 5, m.faces).empty());
    CHECK(surfaceInconsistency(Surface{}, 5, m.faces).empty());
    CHECK(Surface{}.empty());
    CHECK_FALSE(fullSurface().empty());
    CHECK(fullSurface() == fullSurface());
}

TEST_CASE("each inconsistency names the attribute as the result file does", "[surface]") {
    const TriangleMesh m = quadAndTriangle();
    auto problem = [&](auto change) {
        Surface s = fullSurface();
        change(s);
        CHECK(s != fullSurface());
        return surfaceInconsistency(s, 5, m.faces);
    };
    CHECK_THAT(problem([](Surface& s) { s.texcoords(1, 0) = std::numeric_limits<double>::quiet_NaN(); }),
               Catch::Contains("/surface/texcoords holds a NaN"));
    CHECK_THAT(problem([](Surface& s) { s.cornerTexcoords.conservativeResize(2, 3); }),
               Catch::Contains("/surface/corner_texcoords has 2 rows, expected M = 3"));
    CHECK_THAT(problem([](Surface& s) { s.cornerTexcoords(1, 2) = 4; }),
               Catch::Contains("/surface/corner_texcoords: corner 2 of triangle 1 refers to texture coordinate 4 of 4"));
    CHECK_THAT(problem([](Surface& s) { s.cornerTexcoords(0, 0) = -2; }), Catch::Contains("/surface/corner_texcoords"));
    CHECK_THAT(problem([](Surface& s) { s.normalCount = -1; }), Catch::Contains("/surface/normal_count is negative"));
    CHECK_THAT(problem([](Surface& s) { s.normalCount = 1; }),
               Catch::Contains("/surface/corner_normals: corner 0 of triangle 2 refers to normal 1 of 1"));
    CHECK_THAT(problem([](Surface& s) { s.triangleMaterials = {0, 1}; }),
               Catch::Contains("/surface/triangle_materials has 2 entries, expected M = 3"));
    CHECK_THAT(problem([](Surface& s) { s.triangleMaterials[2] = 2; }),
               Catch::Contains("triangle 2 has material 2 of 2"));
    CHECK_THAT(problem([](Surface& s) { s.triangleMaterials.clear(); }),
               Catch::Contains("/surface/materials without /surface/triangle_materials"));
    CHECK_THAT(problem([](Surface& s) { s.materials[1].clear(); }), Catch::Contains("/surface/materials holds an empty name"));
    CHECK_THAT(problem([](Surface& s) { s.materialLibraries[0].name.clear(); }),
               Catch::Contains("/surface/material_libraries holds an empty name"));
    CHECK_THAT(problem([](Surface& s) { s.polygonSizes = {2, 3, 3}; }), Catch::Contains("a polygon of 2 corners"));
    CHECK_THAT(problem([](Surface& s) { s.polygonSizes = {3, 3}; }), Catch::Contains("make 2 triangles, the mesh has M = 3"));
    CHECK_THAT(problem([](Surface& s) { s.polygonSizes = {5, 3}; }), Catch::Contains("make more than 3 triangles"));
    // Group lines: one o, g or s line each, between faces (2 polygons: positions 0 to 2), in order.
    CHECK_THAT(problem([](Surface& s) { s.groupLines[1].line = "usemtl skin"; }), Catch::Contains("/surface/group_lines: line 1"));
    CHECK_THAT(problem([](Surface& s) { s.groupLines[0].line = "o a\nv 0 0 0"; }), Catch::Contains("/surface/group_lines: line 0"));
    CHECK_THAT(problem([](Surface& s) { s.groupLines[2].polygon = 3; }), Catch::Contains("before face 3 of 2"));
    CHECK_THAT(problem([](Surface& s) { s.groupLines[0].polygon = 2; }), Catch::Contains("/surface/group_line_faces: line 1"));
    CHECK_THAT(problem([](Surface& s) { s.sourceVertices[2] = 5; }),
               Catch::Contains("/surface/source_vertices: file vertex 2 maps to vertex 5 of 5"));
}

TEST_CASE("polygons of the triangle list: fans of consecutive triangles, or every triangle its own", "[surface]") {
    Surface s;
    CHECK(polygonFirstTriangles(s, 3) == std::vector<int>{0, 1, 2});
    s.polygonSizes = {4, 3};
    CHECK(polygonFirstTriangles(s, 3) == std::vector<int>{0, 2});
    s.polygonSizes = {3, 5, 4, 3};  // 1 + 3 + 2 + 1 triangles
    CHECK(polygonFirstTriangles(s, 7) == std::vector<int>{0, 1, 4, 6});
    CHECK_THROWS_AS(polygonFirstTriangles(s, 6), Error);
    CHECK_THROWS_AS(polygonFirstTriangles(s, 8), Error);
    s.polygonSizes = {2, 3};
    CHECK_THROWS_AS(polygonFirstTriangles(s, 1), Error);
}

TEST_CASE("slot normals are the unit, area-weighted normals of the slots' triangles", "[surface]") {
    // A flat quad in z = 0 and a small triangle in the x = 1 plane: a shared slot gets a normal
    // tilted towards the larger triangle's, by its area.
    Positions v(6, 3);
    v << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, 0, 0.5, 1, 0.5, 0;
    Triangles f(3, 3);
    f << 0, 1, 2, 0, 2, 3, 1, 5, 4;  // two up (+z, area 0.5 each), one facing +x (area 0.125)
    Triangles slots(3, 3);
    slots << 0, 0, 0, 0, 0, 0, 1, 2, -1;  // slot 0: the quad; 1 and 2: the small triangle; 3: none
    const Positions n = slotNormals(v, f, slots, 4);
    REQUIRE(n.rows() == 4);
    CHECK((n.row(0) - Eigen::RowVector3d(0, 0, 1)).norm() < 1e-15);
    CHECK((n.row(1) - Eigen::RowVector3d(1, 0, 0)).norm() < 1e-15);
    CHECK((n.row(2) - Eigen::RowVector3d(1, 0, 0)).norm() < 1e-15);
    CHECK(n.row(3) == Eigen::RowVector3d(0, 0, 1));  // no triangle: the default
    // One slot over all: (0, 0, 1) * 2 * 1.0 + (1, 0, 0) * 2 * 0.125, normalised.
    Triangles one = Triangles::Zero(3, 3);
    const Eigen::RowVector3d expected = Eigen::RowVector3d(0.25, 0, 2).normalized();
    CHECK((slotNormals(v, f, one, 1).row(0) - expected).norm() < 1e-15);
    // A slot touched only by a collapsed triangle has no direction: the default too.
    Positions flat = v;
    flat.row(5) = flat.row(1);
    CHECK(slotNormals(flat, f, slots, 4).row(1) == Eigen::RowVector3d(0, 0, 1));
}
