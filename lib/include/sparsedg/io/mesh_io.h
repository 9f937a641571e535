#pragma once
// Strict readers and atomic writers for single mesh files. Positions and faces come back
// exactly as written (no reordering, no dropped lines); any problem is an InputError that
// names the file and line. OpenMesh's readers are not used for OBJ/OFF because they silently
// renumber vertices on bad input (METHOD.md section 2).
#include <string>
#include <string_view>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

struct PolygonMesh {
    Positions vertices;
    std::vector<std::vector<int>> polygons;  // 0-based vertex indices, >= 3 per polygon
};

// Parse file contents; `name` is used in error messages only.
PolygonMesh parseObj(std::string_view text, const std::string& name);
PolygonMesh parseOff(std::string_view text, const std::string& name);
PolygonMesh parsePly(std::string_view text, const std::string& name);  // ASCII and binary little-endian

// Reads .obj, .off or .ply by extension (case-insensitive).
PolygonMesh readMeshFile(const std::string& path);

// Fan triangulation (v0, vi, vi+1), the same for every frame.
Triangles triangulate(const std::vector<std::vector<int>>& polygons);

// Writes an OBJ atomically (temporary file in the same folder, then rename). Full double precision.
void writeObj(const std::string& path, const Positions& vertices, const Triangles& faces,
              const std::string& comment = {});

// "stem_0007.obj": item `index` of `count`, numbered with at least 4 digits (more when `count`
// needs them) so that the names of an exported sequence sort in order.
std::string numberedObjName(const std::string& stem, int index, int count);

// Writes `contents` to `path` atomically (write to a temporary sibling, fsync, rename).
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace sdg
