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

// The triangle corners at each vertex, compressed: corners[c] = 3 f + k (corner k of face f) for c
// in [start[v], start[v + 1]). Per-vertex sums over triangles (right-hand sides of the
// reconstruction) gather through it in parallel without write conflicts.
struct VertexCorners {
    std::vector<int> start;    // vertexCount + 1
    std::vector<int> corners;  // 3 per triangle
};
VertexCorners vertexCorners(const Triangles& faces, int vertexCount);

}  // namespace sdg
