#pragma once
// Checks on the reference mesh and connectivity helpers (docs/method.md section 2).
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// Throws InputError naming `name` and the element for: NaN/Inf coordinates, out-of-range or
// repeated indices in a face, zero-area triangles (area below 1e-12 of the mean), unreferenced
// vertices, non-manifold edges (OpenMesh add_face failure). Several components are allowed.
void validateReferenceMesh(const TriangleMesh& mesh, const std::string& name);

// Connected components over shared vertices: component id per vertex, ids 0..count-1.
std::vector<int> vertexComponents(const Triangles& faces, int vertexCount, int* count = nullptr);

// Number of edges used by exactly one triangle.
int boundaryEdgeCount(const Triangles& faces);

}  // namespace sdg
