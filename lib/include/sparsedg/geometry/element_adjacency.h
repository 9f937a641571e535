#pragma once
// Which elements touch: triangles that share an edge, vertices joined by an edge. The SPLOCS
// solver walks it to find the connected part of a component's support (splocs_solver.h), the
// rotation lifting to propagate a consistent branch (rotation_lifting.h).
#include "sparsedg/core/mesh.h"

namespace sdg {

// Triangles sharing an edge (a non-manifold edge links its first triangle with each later one).
ElementAdjacency triangleAdjacency(const Triangles& faces);

// Vertices joined by an edge of some triangle, for `vertexCount` vertices.
ElementAdjacency vertexAdjacency(const Triangles& faces, int vertexCount);

// Every edge once, (a, b) with a < b, in ascending order, with the one or two triangles beside it
// (left: the lower triangle index; right: the next, -1 on the boundary; a third triangle of a
// non-manifold edge is not listed). The drag measure reads their lengths and dihedral angles,
// the weight fit's stillness term their change (weight_fit.h).
struct MeshEdge {
    int a = -1, b = -1;
    int left = -1, right = -1;
};
std::vector<MeshEdge> meshEdges(const Triangles& faces);

// The triangle corners at each vertex, compressed: corners[c] = 3 f + k (corner k of face f) for c
// in [start[v], start[v + 1]). Per-vertex sums over triangles (right-hand sides of the
// reconstruction) gather through it in parallel without write conflicts.
struct VertexCorners {
    std::vector<int> start;    // vertexCount + 1
    std::vector<int> corners;  // 3 per triangle
};
VertexCorners vertexCorners(const Triangles& faces, int vertexCount);

}  // namespace sdg
