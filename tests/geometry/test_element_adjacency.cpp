// meshEdges (geometry/element_adjacency.h): every edge once, sorted, with its triangles.
#include <catch2/catch.hpp>

#include "sparsedg/geometry/element_adjacency.h"

using namespace sdg;

TEST_CASE("meshEdges lists every edge once with the triangles beside it", "[geometry]") {
    // A square (0, 1, 2, 3) split along 0-2, and a third triangle on that diagonal (non-manifold).
    Triangles faces(3, 3);
    faces << 0, 1, 2,
             0, 2, 3,
             2, 0, 4;
    const std::vector<MeshEdge> edges = meshEdges(faces);
    REQUIRE(edges.size() == 7);  // 0-1 0-2 0-3 0-4 1-2 2-3 2-4
    for (size_t i = 1; i < edges.size(); ++i)
        CHECK(std::make_pair(edges[i - 1].a, edges[i - 1].b) < std::make_pair(edges[i].a, edges[i].b));
    for (const MeshEdge& e : edges) {
        CHECK(e.a < e.b);
        if (e.a == 0 && e.b == 2) {
            CHECK(e.left == 0);
            CHECK(e.right == 1);  // the third triangle is not listed
        } else {
            CHECK(e.right == -1);  // a boundary edge
        }
    }
    CHECK(edges[0].a == 0);
    CHECK(edges[0].b == 1);
    CHECK(edges[0].left == 0);
    CHECK(meshEdges(Triangles(0, 3)).empty());
}
