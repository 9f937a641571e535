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

}  // namespace sdg
