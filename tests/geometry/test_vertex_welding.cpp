// Welding split vertices: only copies that coincide in every frame merge.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "../support.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/vertex_welding.h"

using namespace sdg;
using sdg::test::inputErrorOf;

namespace {

Positions rows(std::initializer_list<std::initializer_list<double>> list) {
    Positions p(static_cast<Eigen::Index>(list.size()), 3);
    Eigen::Index r = 0;
    for (const auto& row : list) {
        Eigen::Index c = 0;
        for (double v : row) p(r, c++) = v;
        ++r;
    }
    return p;
}

}  // namespace

TEST_CASE("vertex welding: seam copies merge, touching vertices that part later do not", "[geometry][weld]") {
    // Two triangles of a square stored with separate corners 0..2 and 3..5; 3 copies 0, 4 copies 2.
    Triangles faces(2, 3);
    faces << 0, 1, 2, 3, 4, 5;
    const Positions rest = rows({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    Positions later = rest;
    later.array().col(2) += 0.5;  // everything moves together...
    SECTION("copies that move together") {
        const WeldedFrames w = weldCoincidentVertices(faces, {rest, later}, 1e-9);
        REQUIRE(w.frames[0].rows() == 4);
        CHECK(w.newIndexOf == std::vector<int>{0, 1, 2, 0, 2, 3});
        CHECK(w.faces.row(1) == Eigen::RowVector3i(0, 2, 3));
        CHECK(w.frames[1].row(3) == later.row(5));
        CHECK(w.collapsedFaces == 0);
    }
    SECTION("a copy that leaves in a later frame") {
        later(4, 0) += 0.1;  // ...except vertex 4, which only touches vertex 2 at rest
        const WeldedFrames w = weldCoincidentVertices(faces, {rest, later}, 1e-9);
        CHECK(w.frames[0].rows() == 5);
        CHECK(w.newIndexOf == std::vector<int>{0, 1, 2, 0, 3, 4});
    }
    SECTION("within the tolerance, not beyond") {
        Positions near = rest;
        near(3, 0) = 1e-10;
        CHECK(weldCoincidentVertices(faces, {near}, 1e-9).frames[0].rows() == 4);
        near(3, 0) = 1e-8;
        CHECK(weldCoincidentVertices(faces, {near}, 1e-9).frames[0].rows() == 5);
    }
}

TEST_CASE("vertex welding: unused vertices go, collapsed triangles are dropped", "[geometry][weld]") {
    Triangles faces(2, 3);
    faces << 0, 1, 2, 0, 3, 2;  // vertex 3 coincides with 0: the second triangle collapses
    const Positions p = rows({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {5, 5, 5}});
    const WeldedFrames w = weldCoincidentVertices(faces, {p}, 1e-9);
    CHECK(w.frames[0].rows() == 3);
    CHECK(w.newIndexOf[4] == -1);
    CHECK(w.faces.rows() == 1);
    CHECK(w.keptFaces == std::vector<int>{0});
    CHECK(w.collapsedFaces == 1);
    CHECK_THROWS_AS(weldCoincidentVertices(faces, {p, Positions(2, 3)}, 1e-9), InputError);
}

TEST_CASE("vertex welding: NaN or infinite coordinates are refused before any grid arithmetic", "[geometry][weld]") {
    // A NaN in a frame reached the grid's cell index (float-to-integer cast, then the neighbour's
    // index overflowed: UBSan at vertex_welding.cpp:67, issue 23). Now an InputError naming it.
    Triangles faces(1, 3);
    faces << 0, 1, 2;
    const Positions rest = rows({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()}) {
        Positions broken = rest;
        broken(1, 2) = bad;
        const std::string atRest = inputErrorOf([&] { weldCoincidentVertices(faces, {broken, rest}, 1e-9); });
        CHECK_THAT(atRest, Catch::Contains("frame 0") && Catch::Contains("vertex 1") && Catch::Contains("NaN or infinite"));
        const std::string later = inputErrorOf([&] { weldCoincidentVertices(faces, {rest, rest, broken}, 1e-9); });
        CHECK_THAT(later, Catch::Contains("frame 2") && Catch::Contains("vertex 1"));
    }
    // An unused vertex is checked too: nothing non-finite passes through.
    Positions unused = rows({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {std::nan(""), 0, 0}});
    CHECK_THROWS_AS(weldCoincidentVertices(faces, {unused}, 1e-9), InputError);
    CHECK_THROWS_AS(weldCoincidentVertices(faces, {rest}, std::numeric_limits<double>::quiet_NaN()), ParameterError);
    CHECK_THROWS_AS(weldCoincidentVertices(faces, {rest}, std::numeric_limits<double>::infinity()), ParameterError);
}

TEST_CASE("vertex welding: huge finite coordinates (cells beyond any integer) still weld by distance", "[geometry][weld]") {
    // x / tolerance is far beyond 2^63 here: the cell indices are clamped (no cast overflow), the
    // copies that coincide still merge and the distinct vertices stay apart.
    Triangles faces(2, 3);
    faces << 0, 1, 2, 3, 4, 5;
    const double far = 1e300;
    const Positions p = rows({{far, 0, 0}, {far, 1e290, 0}, {-far, 0, far}, {far, 0, 0}, {-far, 0, far}, {0, -far, 0}});
    const WeldedFrames w = weldCoincidentVertices(faces, {p}, 1e-12);
    CHECK(w.newIndexOf == std::vector<int>{0, 1, 2, 0, 2, 3});
    CHECK(w.frames[0].rows() == 4);
    // Tiny tolerance on ordinary coordinates: x / tolerance overflows to infinity, clamped too.
    const Positions q = rows({{1, 0, 0}, {2, 0, 0}, {0, 3, 0}, {1, 0, 0}, {0, 3, 0}, {0, 0, 4}});
    CHECK(weldCoincidentVertices(faces, {q}, 1e-310).frames[0].rows() == 4);
}
