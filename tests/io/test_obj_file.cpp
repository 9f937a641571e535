// The strict OBJ parser and the plain OBJ writer (io/obj_file.h; docs/method.md section 2): round
// trips bit for bit, every accepted form, errors naming file and line, and the surface read in
// the same pass. (The surface's own cases: tests/io/test_obj_surface.cpp.)
#include <catch2/catch.hpp>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/obj_surface.h"
#include "frame_files.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

}  // namespace

TEST_CASE("OBJ written by writeObj reads back bit-identical", "[obj_file]") {
    test::TempDir dir;
    TriangleMesh mesh = test::icosphere(2);
    mesh.vertices = test::awkwardPositions(mesh.vertices);
    const std::string path = dir.file("round trip.obj");
    writeObj(path, mesh.vertices, mesh.faces, "two\ncomment lines");
    test::requireSameMesh(parseObj(test::readText(path), path), mesh);
    REQUIRE(test::readText(path).rfind("# two\n# comment lines\n", 0) == 0);
}

TEST_CASE("OBJ accepts every face corner form, relative indices and ignored statements", "[obj_file]") {
    const std::string text =
        "# comment\r\n"
        "mtllib a.mtl\r\n"
        "o object\r\n"
        "\r\n"
        "v 0 0 0\r\n"
        "v 1 0 0   \r\n"
        "v 1 1 0 1.0\r\n"
        "v 0 1 0 0.5 0.5 0.5\r\n"
        "vt 0 0\r\nvn 0 0 1\r\ng group\r\ns 1\r\nusemtl red\r\n"
        "f 1/1 2/1 3/1\r\n"
        "f 1//1 3//1 4//1\r\n"
        "f -4/1/1 -3/1/1 -2/1/1 -1/1/1 # quad\r\n"
        "\tf\t1 2 4\n";
    PolygonMesh m = parseObj(text, "forms.obj");
    REQUIRE(m.vertices.rows() == 4);
    REQUIRE(m.vertices(2, 1) == 1.0);
    REQUIRE(m.polygons == std::vector<std::vector<int>>{{0, 1, 2}, {0, 2, 3}, {0, 1, 2, 3}, {0, 1, 3}});
    // Positive indices may point at vertices defined later in the file.
    REQUIRE(parseObj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "late.obj").polygons.size() == 1);
}

TEST_CASE("malformed OBJ lines are InputErrors naming file and line", "[obj_file]") {
    struct Case {
        std::string text;
        long line;
        std::string what;
    };
    const std::string t = kTriangle;  // lines 1-3
    const std::vector<Case> cases = {
        {t + "f 1 2\n", 4, "at least 3"},
        {t + "f 1 2 2\n", 4, "twice"},
        {t + "f 0 1 2\n", 4, "index 0"},
        {t + "f 1 2 4\n", 4, "out of range"},
        {t + "f 1 2 -4\n", 4, "relative"},
        {t + "f 1 2 3\nf 1 2 x\n", 5, "'x'"},
        {t + "f 1/1/1/1 2 3\n", 4, "corner"},
        {t + "f -9223372036854775808 1 2\n", 4, "relative"},
        {t + "f 99999999999999999999 1 2\n", 4, "corner"},
        {t + "f 1/a 2 3\n", 4, "corner"},
        {t + "f 1.5 2 3\n", 4, "corner"},
        {"v 0 0\n" + t + "f 1 2 3\n", 1, "3 coordinates"},
        {"v 0 0 0 0 0\n", 1, "3 coordinates"},
        {"v 0 0 0\nv 1 zero 0\n", 2, "'zero'"},
        {"v 0 0 0\nv 1 0 0\nv nan 1 0\n", 3, "'nan'"},
        {"v 0 0 0\nv inf 0 0\n", 2, "non-finite"},
        {"v 0 0 0\nv 1 -INF 0\n", 2, "non-finite"},
        {"v 0 0 0\nv 1e999 0 0\n", 2, "non-finite"},
        {"v 0 0 0\nv 1,5 0 0\n", 2, "'1,5'"},
        {"v 0 0 0\nv 0x10 0 0\n", 2, "'0x10'"},
        {t + "l 1 2\n", 4, "unexpected line"},
        {"\n\n" + t + "vx 1 2 3\n", 6, "'vx'"},
        {t + "F 1 2 3\n", 4, "'F'"},
    };
    for (const Case& c : cases) {
        INFO(c.text);
        const std::string msg = test::inputErrorOf([&] { parseObj(c.text, "bad.obj"); });
        INFO(msg);
        REQUIRE(msg.rfind("bad.obj:" + std::to_string(c.line) + ": ", 0) == 0);
        REQUIRE(msg.find(c.what) != std::string::npos);
    }
    REQUIRE(test::inputErrorOf([] { parseObj("", "empty.obj"); }).find("no vertices") != std::string::npos);
    REQUIRE(test::inputErrorOf([] { parseObj(kTriangle, "points.obj"); }).find("no faces") != std::string::npos);
}

TEST_CASE("writing into a missing folder throws and creates nothing", "[obj_file]") {
    test::TempDir dir;
    const std::string path = dir.file("no such folder/out.obj");
    try {
        writeObj(path, test::icosphere(0).vertices, test::icosphere(0).faces);
        FAIL("no exception");
    } catch (const Error& e) {
        REQUIRE(std::string(e.what()).find(path) != std::string::npos);
    }
    REQUIRE_THROWS_AS(writeObj(path, test::icosphere(0).vertices, test::icosphere(0).faces), Error);
    REQUIRE(fs::is_empty(dir.path()));
}

TEST_CASE("writeObj refuses non-finite positions and bad indices", "[obj_file]") {
    test::TempDir dir;
    TriangleMesh m = test::icosphere(0);
    m.vertices(3, 1) = std::numeric_limits<double>::quiet_NaN();
    REQUIRE_THROWS_AS(writeObj(dir.file("nan.obj"), m.vertices, m.faces), Error);
    m = test::icosphere(0);
    m.faces(2, 2) = 12;
    REQUIRE_THROWS_AS(writeObj(dir.file("index.obj"), m.vertices, m.faces), Error);
    REQUIRE(fs::is_empty(dir.path()));
}

TEST_CASE("exported sequences are numbered with at least 4 digits, more when the count needs them", "[obj_file]") {
    CHECK(numberedObjName("frame", 0, 1) == "frame_0000.obj");
    CHECK(numberedObjName("frame", 17, 400) == "frame_0017.obj");
    CHECK(numberedObjName("component", 9999, 10000) == "component_9999.obj");
    CHECK(numberedObjName("frame", 123, 12345) == "frame_00123.obj");
}

TEST_CASE("a last line without a newline is fine where the file is complete", "[obj_file]") {
    CHECK(parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3", "last-line.obj").polygons.size() == 1);
}

TEST_CASE("parseObjWithSurface gives parseObj's geometry and parseObjSurface's surface from one pass", "[obj_file]") {
    const std::string text = "mtllib a b.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0 0.5\nvt 1 1\nvn 0 0 1\n"
                             "usemtl red\nf 1/1/1 2/2/1 3/3/1 4/3/1\nusemtl blue green\nf 1 3 4\nf -4/-3 -2/-1 -1/-1\n";
    Surface surface;
    surface.normalCount = 99;  // replaced, not merged
    const PolygonMesh mesh = parseObjWithSurface(text, "rich.obj", &surface);
    const PolygonMesh plain = parseObj(text, "rich.obj");
    CHECK(mesh.vertices == plain.vertices);
    CHECK(mesh.polygons == plain.polygons);
    CHECK(surface == parseObjSurface(text, "rich.obj"));
    CHECK(surface.texcoords.rows() == 3);
    CHECK(surface.normalCount == 1);
    CHECK(surface.materials == std::vector<std::string>{"red", "blue green"});
    CHECK(surface.triangleMaterials == std::vector<int>{0, 0, 1, 1});
    CHECK(surface.polygonSizes == std::vector<int>{4, 3, 3});
    // Fast-path faces (plain indices) have no texture coordinate and no normal.
    CHECK(surface.cornerTexcoords.row(2) == Eigen::RowVector3i(-1, -1, -1));
    CHECK(surface.cornerNormals.row(2) == Eigen::RowVector3i(-1, -1, -1));
    CHECK(surface.cornerTexcoords.row(3) == Eigen::RowVector3i(0, 2, 2));
    REQUIRE(surface.materialLibraries.size() == 1);
    CHECK(surface.materialLibraries[0].name == "a b.mtl");
}

TEST_CASE("parseObjWithSurface reports the geometry's errors before the surface's, and leaves the surface alone on failure", "[obj_file]") {
    const std::string t = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    Surface surface;
    surface.normalCount = 7;
    const auto errorOf = [&](const std::string& text) {
        return test::inputErrorOf([&] { parseObjWithSurface(text, "bad.obj", &surface); });
    };
    // A bad vt on line 4 and a bad face on line 5: the face's error, as parseObj alone gives it.
    CHECK(errorOf(t + "vt x\nf 1 2 4\n") == test::inputErrorOf([&] { parseObj(t + "vt x\nf 1 2 4\n", "bad.obj"); }));
    // The geometry's errors after the loop (an index out of range) come first too.
    CHECK_THAT(errorOf(t + "vn 0 0\nf 1 2 5\n"), Catch::StartsWith("bad.obj:5: vertex index 5 out of range"));
    // With sound geometry, the surface's first error, then the surface's range checks.
    CHECK(errorOf(t + "vt x\nvn 0 0\nf 1 2 3\n") == "bad.obj:4: invalid or non-finite texture coordinate");
    CHECK(errorOf(t + "vn 0 0\nvt x\nf 1 2 3\n") == "bad.obj:4: normal line needs 3 finite numbers");
    CHECK(errorOf(t + "f 1/0 2/1 3/1\n") == "bad.obj:4: invalid face corner '1/0'");
    CHECK(errorOf(t + "vt 0 0\nf 1/-2 2/1 3/1\n") == "bad.obj:5: relative texture coordinate index -2 refers before the first");
    CHECK(errorOf(t + "f 1/2 2/2 3/2\nvt 0 0\n") == "bad.obj:4: texture coordinate index 2 out of range (1 vt lines)");
    CHECK(errorOf(t + "usemtl\nf 1 2 3\n") == "bad.obj:4: usemtl without a material name");
    CHECK(surface.normalCount == 7);
}
