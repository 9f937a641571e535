// Building a sequence from frames in memory (io/make_sequence.h): the checks every importer's
// frames get, and frames kept as given.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/make_sequence.h"
#include "../support.h"

using namespace sdg;

TEST_CASE("makeSequence applies the same checks to in-memory data", "[make_sequence]") {
    TriangleMesh mesh = test::icosphere(0);
    MeshSequence s = makeSequence(mesh.faces, {mesh.vertices, mesh.vertices * 2.0}, {"a", "b"});
    REQUIRE(s.frameCount() == 2);
    REQUIRE(s.frameNames == std::vector<std::string>{"a", "b"});
    REQUIRE(makeSequence(mesh.faces, {mesh.vertices}, {}).frameNames == std::vector<std::string>{"frame 0"});

    Positions nan = mesh.vertices;
    nan(3, 0) = std::numeric_limits<double>::quiet_NaN();
    REQUIRE(test::inputErrorOf([&] { makeSequence(mesh.faces, {mesh.vertices, nan}, {"a", "b"}); }) ==
            "b: vertex 3 has a NaN or infinite coordinate");
    REQUIRE(test::inputErrorOf([&] { makeSequence(mesh.faces, {mesh.vertices, mesh.vertices.topRows(11)}, {"a", "b"}); })
                .find("b: has 11 vertices but a has 12") == 0);
    REQUIRE_THROWS_AS(makeSequence(mesh.faces, {}, {}), InputError);
    REQUIRE_THROWS_AS(makeSequence(mesh.faces, {mesh.vertices}, {"a", "b"}), InputError);
    Triangles outOfRange = mesh.faces;
    outOfRange(0, 0) = 12;
    REQUIRE(test::inputErrorOf([&] { makeSequence(outOfRange, {mesh.vertices}, {"a"}); }).find("a: face 0 ") == 0);
}

TEST_CASE("makeSequence keeps the frames, faces and names it is given, bit for bit", "[make_sequence]") {
    const TriangleMesh mesh = test::icosphere(1);
    Positions moved = mesh.vertices;
    moved(0, 0) = std::nextafter(moved(0, 0), 2.0);
    const MeshSequence s = makeSequence(mesh.faces, {mesh.vertices, moved}, {"first", "second"});
    CHECK(s.faces == mesh.faces);
    CHECK(s.frames[0] == mesh.vertices);
    CHECK(s.frames[1] == moved);
    CHECK(s.surface.empty());
    // Later frames may degenerate (a pose can collapse a triangle); only the reference is checked.
    const Positions flat = Positions::Zero(mesh.vertices.rows(), 3);
    CHECK_NOTHROW(makeSequence(mesh.faces, {mesh.vertices, flat}, {"rest", "flat"}));
    CHECK_THROWS_AS(makeSequence(mesh.faces, {flat, mesh.vertices}, {"flat", "rest"}), InputError);
}
