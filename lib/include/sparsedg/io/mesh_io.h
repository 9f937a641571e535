#pragma once
// Strict parsers and the OBJ writer for single meshes. Positions and faces come back exactly as
// written (no reordering, no dropped lines); any problem is an InputError that names the file and
// line. OpenMesh's readers are not used for OBJ/OFF because they silently renumber vertices on bad
// input (docs/method.md section 2). Which file extension goes to which parser is the frame-folder
// importer's business (io/frame_folder_importer.h: readMeshFile).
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

// Fan triangulation (v0, vi, vi+1), the same for every frame.
Triangles triangulate(const std::vector<std::vector<int>>& polygons);

// The extension of the OBJ files the core and the applications write.
inline constexpr const char* kObjExtension = ".obj";

// Writes an OBJ atomically (io/atomic_file.h). Full double precision.
void writeObj(const std::string& path, const Positions& vertices, const Triangles& faces,
              const std::string& comment = {});

// "stem_0007.obj": item `index` of `count`, numbered with at least 4 digits (more when `count`
// needs them) so that the names of an exported sequence sort in order.
std::string numberedObjName(const std::string& stem, int index, int count);

}  // namespace sdg
