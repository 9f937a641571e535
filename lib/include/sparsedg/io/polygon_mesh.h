#pragma once
// A mesh of polygons as a frame file holds it, before triangulation: what the strict frame
// parsers return (io/obj_file.h, io/off_file.h, io/ply_file.h; OpenMesh's readers are not used
// for them because they silently renumber vertices on bad input, docs/method.md section 2), and
// the one triangulation every frame gets. Which file extension goes to which parser is the
// frame-folder importer's business (io/frame_folder_importer.h: readMeshFile).
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

struct PolygonMesh {
    Positions vertices;
    std::vector<std::vector<int>> polygons;  // 0-based vertex indices, >= 3 per polygon
};

// Fan triangulation (v0, vi, vi+1), the same for every frame.
Triangles triangulate(const std::vector<std::vector<int>>& polygons);

}  // namespace sdg
