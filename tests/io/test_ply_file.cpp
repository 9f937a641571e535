// The strict PLY parser (io/ply_file.h; docs/method.md section 2): ASCII and binary little-endian
// read bit for bit, and errors naming file and line or element.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/ply_file.h"
#include "frame_files.h"
#include "../support.h"

using namespace sdg;

namespace {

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
        s += "0 " + test::g17(m.vertices(i, 0)) + " " + test::g17(m.vertices(i, 1)) + " " + test::g17(m.vertices(i, 2)) + "\r\n";
    for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
        s += "3 " + std::to_string(m.faces(f, 0)) + " " + std::to_string(m.faces(f, 1)) + " " + std::to_string(m.faces(f, 2)) + "\r\n";
    return s;
}

}  // namespace

TEST_CASE("PLY, ASCII and binary, reads back bit-identical", "[ply_file]") {
    TriangleMesh mesh = test::icosphere(1);
    mesh.vertices = test::awkwardPositions(mesh.vertices);
    test::requireSameMesh(parsePly(plyAsciiText(mesh), "a.ply"), mesh);
    test::requireSameMesh(parsePly(plyBinaryText(mesh, false), "b.ply"), mesh);
    test::requireSameMesh(parsePly(plyBinaryText(mesh, true), "c.ply"), mesh);
}

TEST_CASE("binary PLY with float positions", "[ply_file]") {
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

TEST_CASE("malformed PLY files are InputErrors naming file and element", "[ply_file]") {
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

TEST_CASE("a PLY header that ends the file without a newline is an input error (fuzzer find)", "[ply_file]") {
    const std::string text =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list int16 int vertex_indices\nend_header";
    CHECK_THROWS_AS(sdg::parsePly(text, "cut.ply"), sdg::InputError);
}
