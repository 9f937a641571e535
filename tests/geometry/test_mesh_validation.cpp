// Reference-mesh checks and connectivity helpers (docs/method.md section 2).
#include <catch2/catch.hpp>

#include <limits>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/mesh_validation.h"
#include "../support.h"

using namespace sdg;

namespace {

std::string validationError(const TriangleMesh& mesh) {
    try {
        validateReferenceMesh(mesh, "ref.obj");
    } catch (const InputError& e) {
        return e.what();
    }
    FAIL("no InputError thrown");
    return {};
}

// Two triangles sharing the edge (0, 1), plus whatever is appended.
TriangleMesh twoTriangles() {
    TriangleMesh m;
    m.vertices.resize(4, 3);
    m.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0;
    m.faces.resize(2, 3);
    m.faces << 0, 1, 2, 1, 0, 3;
    return m;
}

}  // namespace

TEST_CASE("valid meshes pass", "[mesh_validation]") {
    REQUIRE_NOTHROW(validateReferenceMesh(test::icosphere(2), "sphere"));
    REQUIRE_NOTHROW(validateReferenceMesh(test::box(1, 2, 3, 2, 3, 4), "box"));
    REQUIRE_NOTHROW(validateReferenceMesh(test::grid(1, 1, 5, 4), "grid"));
    REQUIRE_NOTHROW(validateReferenceMesh(twoTriangles(), "pair"));
    // The zero-area threshold is relative: a mesh in tiny units is fine.
    TriangleMesh tiny = test::icosphere(1);
    tiny.vertices *= 1e-9;
    REQUIRE_NOTHROW(validateReferenceMesh(tiny, "tiny"));
}

TEST_CASE("NaN, index range and repeated indices are rejected with the element", "[mesh_validation]") {
    TriangleMesh m = test::icosphere(0);
    m.vertices(7, 2) = std::numeric_limits<double>::infinity();
    REQUIRE(validationError(m) == "ref.obj: vertex 7 has a NaN or infinite coordinate");
    m = test::icosphere(0);
    m.faces(5, 1) = 12;
    REQUIRE(validationError(m).find("ref.obj: face 5 (") == 0);
    REQUIRE(validationError(m).find("out of range") != std::string::npos);
    m = test::icosphere(0);
    m.faces(4, 2) = m.faces(4, 0);
    REQUIRE(validationError(m).find("ref.obj: face 4 (") == 0);
    REQUIRE(validationError(m).find("repeats a vertex") != std::string::npos);
    REQUIRE(validationError(TriangleMesh{}).find("no vertices") != std::string::npos);
}

TEST_CASE("zero-area triangle", "[mesh_validation]") {
    TriangleMesh m = twoTriangles();
    m.vertices.row(3) << 0.5, 0, 0;  // on the shared edge: face 1 is degenerate
    const std::string msg = validationError(m);
    REQUIRE(msg.find("ref.obj: face 1 (1 0 3) has zero area") == 0);
    // Just above the relative threshold is accepted.
    m.vertices.row(3) << 0.5, -1e-9, 0;
    REQUIRE_NOTHROW(validateReferenceMesh(m, "ok"));
}

TEST_CASE("unreferenced vertex", "[mesh_validation]") {
    TriangleMesh m = twoTriangles();
    m.vertices.conservativeResize(5, 3);
    m.vertices.row(4) << 5, 5, 5;
    REQUIRE(validationError(m).find("ref.obj: vertex 4 is not used by any triangle") == 0);
}

TEST_CASE("non-manifold edge: three triangles on one edge", "[mesh_validation]") {
    TriangleMesh m = twoTriangles();
    m.vertices.conservativeResize(5, 3);
    m.vertices.row(4) << 0.5, 0, 1;
    m.faces.conservativeResize(3, 3);
    m.faces.row(2) << 0, 1, 4;
    const std::string msg = validationError(m);
    INFO(msg);
    REQUIRE(msg.find("ref.obj: non-manifold input at face 2 (0 1 4)") == 0);
    REQUIRE(msg.find("edge (0, 1)") != std::string::npos);
}

TEST_CASE("inconsistent orientation and duplicate faces are reported by face", "[mesh_validation]") {
    TriangleMesh m = twoTriangles();
    m.faces.row(1) << 0, 1, 3;  // same direction over (0, 1) as face 0
    REQUIRE(validationError(m).find("ref.obj: non-manifold input at face 1") == 0);
    m = test::icosphere(0);
    m.faces.conservativeResize(21, 3);
    m.faces.row(20) = m.faces.row(3);
    REQUIRE(validationError(m).find("ref.obj: non-manifold input at face 20") == 0);
}

TEST_CASE("several components are allowed", "[mesh_validation]") {
    TriangleMesh a = test::icosphere(1), b = test::grid(1, 1, 3, 3);
    TriangleMesh m;
    m.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
    m.vertices << a.vertices, (b.vertices.rowwise() + Eigen::RowVector3d(5, 0, 0));
    m.faces.resize(a.faces.rows() + b.faces.rows(), 3);
    m.faces << a.faces, (b.faces.array() + static_cast<int>(a.vertices.rows())).matrix();
    REQUIRE_NOTHROW(validateReferenceMesh(m, "two"));
    int count = 0;
    std::vector<int> comp = vertexComponents(m.faces, static_cast<int>(m.vertices.rows()), &count);
    REQUIRE(count == 2);
    REQUIRE(comp.front() == 0);
    REQUIRE(comp.back() == 1);
    REQUIRE(comp[static_cast<size_t>(a.vertices.rows()) - 1] == 0);
    REQUIRE(comp[static_cast<size_t>(a.vertices.rows())] == 1);
}

TEST_CASE("vertexComponents: isolated vertices are their own component", "[mesh_validation]") {
    Triangles f(1, 3);
    f << 3, 1, 2;
    int count = 0;
    REQUIRE(vertexComponents(f, 5, &count) == std::vector<int>{0, 1, 1, 1, 2});
    REQUIRE(count == 3);
    REQUIRE_THROWS_AS(vertexComponents(f, 3), InputError);
}

TEST_CASE("boundary edge count", "[mesh_validation]") {
    REQUIRE(boundaryEdgeCount(test::grid(2, 1, 5, 3).faces) == 2 * (5 + 3));
    REQUIRE(boundaryEdgeCount(test::grid(1, 1, 1, 1).faces) == 4);
    REQUIRE(boundaryEdgeCount(test::icosphere(2).faces) == 0);
    REQUIRE(boundaryEdgeCount(test::box(1, 1, 1, 2, 2, 2).faces) == 0);
    REQUIRE(boundaryEdgeCount(Triangles(0, 3)) == 0);
}
