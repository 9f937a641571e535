// Strict OBJ/OFF/PLY readers and atomic writers (docs/method.md section 2).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/mesh_io.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

// Positions with awkward values: irrational, tiny, huge, negative, subnormal.
Positions awkwardPositions(const Positions& base) {
    Positions p = base;
    for (Eigen::Index i = 0; i < p.rows(); ++i)
        for (int k = 0; k < 3; ++k) p(i, k) = p(i, k) * M_PI * std::pow(10.0, static_cast<double>((i * 3 + k) % 41 - 20)) - 1.0 / 3.0;
    p(0, 0) = 1e-310;  // subnormal
    p(1, 1) = -1.7976931348623157e308;
    return p;
}

std::string g17(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string offText(const TriangleMesh& m) {
    std::string s = "OFF\n# written by the test\n" + std::to_string(m.vertices.rows()) + " " + std::to_string(m.faces.rows()) + " 0\n";
    for (Eigen::Index i = 0; i < m.vertices.rows(); ++i)
        s += g17(m.vertices(i, 0)) + " " + g17(m.vertices(i, 1)) + " " + g17(m.vertices(i, 2)) + "\n";
    for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
        s += "3 " + std::to_string(m.faces(f, 0)) + " " + std::to_string(m.faces(f, 1)) + " " + std::to_string(m.faces(f, 2)) + "\n";
    return s;
}

template <typename T>
void appendLE(std::string& s, T value) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));  // the test machine is little-endian
    s.append(reinterpret_cast<const char*>(b), sizeof(T));
}

// Binary PLY with double positions, an extra float property and uchar/int face lists.
std::string plyBinaryText(const TriangleMesh& m, bool uintIndices) {
    std::string s = "ply\nformat binary_little_endian 1.0\ncomment test\nelement vertex " + std::to_string(m.vertices.rows()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nproperty float quality\nelement face " +
                    std::to_string(m.faces.rows()) + "\nproperty list uchar " + (uintIndices ? "uint" : "int") +
                    " vertex_indices\nend_header\n";
    for (Eigen::Index i = 0; i < m.vertices.rows(); ++i) {
        for (int k = 0; k < 3; ++k) appendLE<double>(s, m.vertices(i, k));
        appendLE<float>(s, 0.5f);
    }
    for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
        appendLE<uint8_t>(s, 3);
        for (int k = 0; k < 3; ++k) {
            if (uintIndices) appendLE<uint32_t>(s, static_cast<uint32_t>(m.faces(f, k)));
            else appendLE<int32_t>(s, m.faces(f, k));
        }
    }
    return s;
}

std::string plyAsciiText(const TriangleMesh& m) {
    std::string s = "ply\r\nformat ascii 1.0\r\nelement vertex " + std::to_string(m.vertices.rows()) +
                    "\r\nproperty float nx\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\nelement face " +
                    std::to_string(m.faces.rows()) + "\r\nproperty list int int vertex_indices\r\nend_header\r\n";
    for (Eigen::Index i = 0; i < m.vertices.rows(); ++i)
        s += "0 " + g17(m.vertices(i, 0)) + " " + g17(m.vertices(i, 1)) + " " + g17(m.vertices(i, 2)) + "\r\n";
    for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
        s += "3 " + std::to_string(m.faces(f, 0)) + " " + std::to_string(m.faces(f, 1)) + " " + std::to_string(m.faces(f, 2)) + "\r\n";
    return s;
}

void requireSameMesh(const PolygonMesh& read, const TriangleMesh& expected) {
    REQUIRE(read.vertices.rows() == expected.vertices.rows());
    // Bit-identical, not approximately equal.
    REQUIRE(std::memcmp(read.vertices.data(), expected.vertices.data(), sizeof(double) * expected.vertices.size()) == 0);
    REQUIRE(triangulate(read.polygons) == expected.faces);
}

const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

}  // namespace

TEST_CASE("OBJ written by writeObj reads back bit-identical", "[mesh_io]") {
    test::TempDir dir;
    TriangleMesh mesh = test::icosphere(2);
    mesh.vertices = awkwardPositions(mesh.vertices);
    const std::string path = dir.file("round trip.obj");
    writeObj(path, mesh.vertices, mesh.faces, "two\ncomment lines");
    requireSameMesh(readMeshFile(path), mesh);
    REQUIRE(test::readText(path).rfind("# two\n# comment lines\n", 0) == 0);
}

TEST_CASE("OFF and PLY (ASCII and binary) read back bit-identical", "[mesh_io]") {
    test::TempDir dir;
    TriangleMesh mesh = test::icosphere(1);
    mesh.vertices = awkwardPositions(mesh.vertices);
    test::writeText(dir.file("a.off"), offText(mesh));
    requireSameMesh(readMeshFile(dir.file("a.off")), mesh);
    test::writeText(dir.file("a.ply"), plyAsciiText(mesh));
    requireSameMesh(readMeshFile(dir.file("a.ply")), mesh);
    test::writeText(dir.file("b.PLY"), plyBinaryText(mesh, false));
    requireSameMesh(readMeshFile(dir.file("b.PLY")), mesh);
    test::writeText(dir.file("c.ply"), plyBinaryText(mesh, true));
    requireSameMesh(readMeshFile(dir.file("c.ply")), mesh);
}

TEST_CASE("binary PLY with float positions", "[mesh_io]") {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list int uint vertex_index\nend_header\n";
    const float xyz[9] = {0.1f, 0, 0, 1, 0, 0, 0, 1, 0};
    for (float v : xyz) appendLE<float>(s, v);
    appendLE<int32_t>(s, 3);
    for (uint32_t i : {0u, 1u, 2u}) appendLE<uint32_t>(s, i);
    PolygonMesh m = parsePly(s, "f.ply");
    REQUIRE(m.vertices(0, 0) == static_cast<double>(0.1f));
    REQUIRE(m.polygons == std::vector<std::vector<int>>{{0, 1, 2}});
}

TEST_CASE("OBJ accepts every face corner form, relative indices and ignored statements", "[mesh_io]") {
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

TEST_CASE("triangulate is a fan from the first vertex", "[mesh_io]") {
    Triangles t = triangulate({{0, 1, 2}, {3, 4, 5, 6, 7}});
    Triangles expected(4, 3);
    expected << 0, 1, 2, 3, 4, 5, 3, 5, 6, 3, 6, 7;
    REQUIRE(t == expected);
}

TEST_CASE("malformed OBJ lines are InputErrors naming file and line", "[mesh_io]") {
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

TEST_CASE("OFF: valid forms", "[mesh_io]") {
    PolygonMesh m = parseOff("# leading comment\nOFF 4 2 0\n0 0 0\n1 0 0 # trailing comment\n\n1 1 0\n0 1 0\n"
                             "3 0 1 2\n4 0 1 2 3 255 0 0\n# end\n",
                             "ok.off");
    REQUIRE(m.vertices.rows() == 4);
    REQUIRE(m.polygons == std::vector<std::vector<int>>{{0, 1, 2}, {0, 1, 2, 3}});
    REQUIRE(parseOff("OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2", "noedges.off").polygons.size() == 1);
}

TEST_CASE("malformed OFF files are InputErrors naming file and line", "[mesh_io]") {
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

TEST_CASE("malformed PLY files are InputErrors naming file and element", "[mesh_io]") {
    const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                               "element face 1\nproperty list uchar int vertex_indices\nend_header\n";  // 9 lines
    const std::string v = "0 0 0\n1 0 0\n0 1 0\n";
    struct Case {
        std::string text;
        std::string where;  // "bad.ply:<line>: " or "bad.ply: "
        std::string what;
    };
    const std::vector<Case> cases = {
        {header + "0 0 0\n1 0 0\n", "bad.ply:11: ", "truncated: vertex 2"},
        {header + v, "bad.ply:", "face"},
        {header + v + "3 0 1 2\n3 0 1 2\n", "bad.ply:14: ", "extra data"},
        {header + v + "3 0 1 5\n", "bad.ply: ", "face 0: vertex index 5 out of range"},
        {header + v + "4 0 1 2\n", "bad.ply:13: ", "face 0: list length"},
        {header + v + "3 0 1 2 7\n", "bad.ply:13: ", "face 0: 1 extra values"},
        {header + v + "3 0 1 9223372036854775807\n", "bad.ply:13: ", "face 0: invalid integer"},
        {header + v + "256 0 1 2\n", "bad.ply:13: ", "face 0: invalid integer '256'"},
        {header + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "bad.ply:11: ", "vertex 1"},
        {header + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "bad.ply:11: ", "vertex 1: too few"},
        {"ply\nformat binary_big_endian 1.0\nend_header\n", "bad.ply:2: ", "unsupported"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "bad.ply:4: ", "end_header"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nelement face 1\n"
         "property list uchar int vertex_indices\nend_header\n" + v + "3 0 1 2\n", "bad.ply:3: ", "x, y or z"},
        {"ply\nformat ascii 1.0\nelement vertex 99999 \nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + v + "3 0 1 2\n", "bad.ply:3: ", "truncated"},
        {"plyx\n", "bad.ply:1: ", "not a PLY"},
        {"ply\nformat ascii 1.0\nbogus line\n", "bad.ply:3: ", "unexpected header"},
    };
    for (const Case& c : cases) {
        INFO(c.text);
        const std::string msg = test::inputErrorOf([&] { parsePly(c.text, "bad.ply"); });
        INFO(msg);
        REQUIRE(msg.rfind(c.where, 0) == 0);
        REQUIRE(msg.find(c.what) != std::string::npos);
    }
    // Binary: a file cut short and a file with trailing bytes.
    const std::string good = plyBinaryText(test::icosphere(0), false);
    REQUIRE(parsePly(good, "good.ply").polygons.size() == 20);
    REQUIRE(test::inputErrorOf([&] { parsePly(good.substr(0, good.size() - 3), "cut.ply"); }).find("cut.ply: truncated binary data in face 19 (list of 3 values)") == 0);
    REQUIRE(test::inputErrorOf([&] { parsePly(good.substr(0, good.size() - 13), "cut.ply"); }) == "cut.ply: truncated binary data in face 19");
    REQUIRE(test::inputErrorOf([&] { parsePly(good + "xy", "long.ply"); }).find("long.ply: 2 bytes of extra data") == 0);
}

TEST_CASE("readMeshFile: extensions, unreadable, empty and binary files", "[mesh_io]") {
    test::TempDir dir;
    const std::string tri = std::string(kTriangle) + "f 1 2 3\n";
    test::writeText(dir.file("UPPER.OBJ"), tri);
    REQUIRE(readMeshFile(dir.file("UPPER.OBJ")).polygons.size() == 1);
    test::writeText(dir.file("mixed.Off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    REQUIRE(readMeshFile(dir.file("mixed.Off")).vertices.rows() == 3);

    auto msg = test::inputErrorOf([&] { readMeshFile(dir.file("missing.obj")); });
    REQUIRE(msg.find("missing.obj") != std::string::npos);
    REQUIRE(msg.find("cannot open") != std::string::npos);

    test::writeText(dir.file("empty.obj"), "");
    REQUIRE(test::inputErrorOf([&] { readMeshFile(dir.file("empty.obj")); }).find("empty.obj: empty file") != std::string::npos);

    std::string junk = "v 0 0 0\nv 1 0 0\n";
    for (int i = 0; i < 256; ++i) junk += static_cast<char>((i * 37) & 0xff);
    test::writeText(dir.file("junk.obj"), junk);
    msg = test::inputErrorOf([&] { readMeshFile(dir.file("junk.obj")); });
    REQUIRE(msg.find("junk.obj:3: binary data") != std::string::npos);
    test::writeText(dir.file("junk.ply"), junk);
    REQUIRE(test::inputErrorOf([&] { readMeshFile(dir.file("junk.ply")); }).find("junk.ply:1: not a PLY") != std::string::npos);

    test::writeText(dir.file("mesh.stl"), tri);
    REQUIRE(test::inputErrorOf([&] { readMeshFile(dir.file("mesh.stl")); }).find("unsupported file type '.stl'") != std::string::npos);

    fs::create_directory(dir.file("folder.obj"));
    REQUIRE(test::inputErrorOf([&] { readMeshFile(dir.file("folder.obj")); }).find("folder") != std::string::npos);
}

TEST_CASE("an OFF reference frame of the STED data", "[mesh_io]") {
    PolygonMesh m = readMeshFile(test::dataPath("sted/sted_test1/orig/frame_0000.off"));
    REQUIRE(m.vertices.rows() == 162);
    REQUIRE(m.polygons.size() == 320);
    REQUIRE(m.vertices(0, 0) == -1.5771933363574009);
}

TEST_CASE("writing into a missing folder throws and creates nothing", "[mesh_io]") {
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

TEST_CASE("writeObj refuses non-finite positions and bad indices", "[mesh_io]") {
    test::TempDir dir;
    TriangleMesh m = test::icosphere(0);
    m.vertices(3, 1) = std::numeric_limits<double>::quiet_NaN();
    REQUIRE_THROWS_AS(writeObj(dir.file("nan.obj"), m.vertices, m.faces), Error);
    m = test::icosphere(0);
    m.faces(2, 2) = 12;
    REQUIRE_THROWS_AS(writeObj(dir.file("index.obj"), m.vertices, m.faces), Error);
    REQUIRE(fs::is_empty(dir.path()));
}

TEST_CASE("a PLY header that ends the file without a newline is an input error (fuzzer find)", "[mesh_io][ply]") {
    const std::string text =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list int16 int vertex_indices\nend_header";
    CHECK_THROWS_AS(sdg::parsePly(text, "cut.ply"), sdg::InputError);
    // A last line without a newline is fine where the file is complete.
    CHECK(sdg::parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3", "last-line.obj").polygons.size() == 1);
}

TEST_CASE("exported sequences are numbered with at least 4 digits, more when the count needs them", "[mesh_io]") {
    CHECK(numberedObjName("frame", 0, 1) == "frame_0000.obj");
    CHECK(numberedObjName("frame", 17, 400) == "frame_0017.obj");
    CHECK(numberedObjName("component", 9999, 10000) == "component_9999.obj");
    CHECK(numberedObjName("frame", 123, 12345) == "frame_00123.obj");
}
