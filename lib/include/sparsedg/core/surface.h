#pragma once
// What an input file says about a mesh's surface beyond positions and triangles: texture
// coordinates per corner, normal slots per corner, material groups and libraries, the faces as
// the file wrote them (polygons), and the file's own vertex order. Read by the importers
// (io/importer.h: OBJ frames, Assimp scenes), stored in the result file's optional /surface group
// (io/result_file.h) and written back by every export (io/obj_surface.h for OBJ, the glTF
// writer in lib/gltf). Nothing here changes the geometry: decompositions ignore it.
//
// The types (Surface, MaterialLibrary, Texcoords) are in core/mesh.h, beside MeshSequence, which
// carries one; this header has what is computed from them.
//
// Every per-corner table has the rows of the mesh's triangle list (M x 3, the same corners in
// the same order as Triangles); -1 is "none" for that corner. An attribute that no corner has
// is empty (0 rows), and a Surface with nothing in it is empty(): its exports are exactly those
// of a mesh without one.
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// Empty if `surface` fits a mesh of `vertexCount` vertices and these triangles, else what is
// wrong (naming the attribute as the result file does: "/surface/corner_texcoords: ...").
std::string surfaceInconsistency(const Surface& surface, Eigen::Index vertexCount, const Triangles& faces);

// The polygons of the triangle list as `surface.polygonSizes` groups them (fan), each polygon's
// triangle rows: polygon p is triangles firstTriangle[p] .. firstTriangle[p] + size - 3. Without
// polygon sizes every triangle is a polygon. Throws Error when the sizes do not add up.
std::vector<int> polygonFirstTriangles(const Surface& surface, Eigen::Index triangleCount);

// One unit normal per slot (slotCount x 3): the area-weighted sum of the normals of the
// triangles that have a corner in the slot, normalised; (0, 0, 1) for a slot that no triangle
// of nonzero area touches. `cornerSlots` is M x 3 (-1: the corner has none).
Positions slotNormals(const Positions& vertices, const Triangles& faces, const Triangles& cornerSlots, int slotCount);

}  // namespace sdg
