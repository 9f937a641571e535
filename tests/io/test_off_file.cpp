// The strict OFF parser (io/off_file.h; docs/method.md section 2): bit-for-bit reading, the
// accepted forms, and errors naming file and line.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/off_file.h"
#include "frame_files.h"
#include "../support.h"

using namespace sdg;

namespace {

std::string offText(const TriangleMesh& m) {
    std::string s = "OFF\n# written by the test\n" + std::to_string(m.vertices.rows()) + " " + std::to_string(m.faces.rows()) + " 0\n";
    for (Eigen::Index i = 0; i < m.vertices.rows(); ++i)
        s += test::g17(m.vertices(i, 0)) + " " + test::g17(m.vertices(i, 1)) + " " + test::g17(m.vertices(i, 2)) + "\n";
    for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
        s += "3 " + std::to_string(m.faces(f, 0)) + " " + std::to_string(m.faces(f, 1)) + " " + std::to_string(m.faces(f, 2)) + "\n";
    return s;
}

}  // namespace

TEST_CASE("OFF reads back bit-identical", "[off_file]") {
    TriangleMesh mesh = test::icosphere(1);
    mesh.vertices = test::awkwardPositions(mesh.vertices);
    test::requireSameMesh(parseOff(offText(mesh), "a.off"), mesh);
}

TEST_CASE("OFF: valid forms", "[off_file]") {
    PolygonMesh m = parseOff("# leading comment\nOFF 4 2 0\n0 0 0\n1 0 0 # trailing comment\n\n1 1 0\n0 1 0\n"
                             "3 0 1 2\n4 0 1 2 3 255 0 0\n# end\n",
                             "ok.off");
    REQUIRE(m.vertices.rows() == 4);
    REQUIRE(m.polygons == std::vector<std::vector<int>>{{0, 1, 2}, {0, 1, 2, 3}});
    REQUIRE(parseOff("OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2", "noedges.off").polygons.size() == 1);
}

TEST_CASE("malformed OFF files are InputErrors naming file and line", "[off_file]") {
    struct Case {
        std::string text;
        long line;
        std::string what;
    };
    const std::string v = "0 0 0\n1 0 0\n0 1 0\n";  // three vertex lines
    const std::vector<Case> cases = {
        {"OFX\n3 1 0\n" + v + "3 0 1 2\n", 1, "header"},
        {"OFF\n3 x 0\n" + v + "3 0 1 2\n", 2, "face count"},
        {"OFF\n-3 1 0\n" + v + "3 0 1 2\n", 2, "vertex count"},
        {"OFF\n3\n" + v + "3 0 1 2\n", 2, "counts"},
        {"OFF\n0 1 0\n", 2, "vertex count is 0"},
        {"OFF\n3 0 0\n" + v, 2, "face count is 0"},
        {"OFF\n99999999 1 0\n" + v, 5, "truncated: found 3 of 99999999 vertices"},
        {"OFF\n3 99999999 0\n" + v + "3 0 1 2\n", 6, "truncated: found 1 of 99999999 faces"},
        {"OFF\n", 1, "truncated"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n", 4, "truncated: found 2 of 3 vertices"},
        {"OFF\n3 2 0\n" + v + "3 0 1 2\n", 6, "truncated: found 1 of 2 faces"},
        {"OFF\n3 1 0\n" + v + "3 0 1 2\ngarbage\n", 7, "after the last face"},
        {"OFF\n3 1 0\n" + v + "3 0 1 2\n3 0 1 2\n", 7, "after the last face"},
        {"OFF\n3 1 0\n" + v + "3 0 1 3\n", 6, "out of range"},
        {"OFF\n3 1 0\n" + v + "3 0 1 -1\n", 6, "out of range"},
        {"OFF\n3 1 0\n" + v + "2 0 1\n", 6, "at least 3"},
        {"OFF\n3 1 0\n" + v + "3 0 1 1\n", 6, "twice"},
        {"OFF\n3 1 0\n" + v + "3 0 1\n", 6, "declares 3"},
        {"OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", 4, "'nan'"},
        {"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", 4, "3 coordinates"},
    };
    for (const Case& c : cases) {
        INFO(c.text);
        const std::string msg = test::inputErrorOf([&] { parseOff(c.text, "bad.off"); });
        INFO(msg);
        REQUIRE(msg.rfind("bad.off:" + std::to_string(c.line) + ": ", 0) == 0);
        REQUIRE(msg.find(c.what) != std::string::npos);
    }
}

TEST_CASE("an OFF reference frame of the STED data", "[off_file]") {
    const std::string path = test::dataPath("sted/sted_test1/orig/frame_0000.off");
    PolygonMesh m = parseOff(test::readText(path), path);
    REQUIRE(m.vertices.rows() == 162);
    REQUIRE(m.polygons.size() == 320);
    REQUIRE(m.vertices(0, 0) == -1.5771933363574009);
}
