#pragma once
// The importer of a folder of frames, one OBJ, OFF or PLY file per frame in natural order, with
// the validation of docs/method.md section 2. The frame file formats (which extension goes to
// which parser: io/obj_file.h, io/off_file.h, io/ply_file.h) are listed here and nowhere else.
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/io/polygon_mesh.h"

namespace sdg {

// For the registry (io/importer.h): reads folders; a frame file stands for its folder.
Importer frameFolderImporter();

// ".obj", ".off", ".ply".
const std::vector<std::string>& frameFileExtensions();

// Reads one frame file by its extension (case-insensitive). With `surface`, also what an OBJ
// says about its surface, from the same pass over the text (io/obj_file.h: parseObjWithSurface),
// and the material libraries beside it (io/obj_surface.h); other formats give an empty one.
PolygonMesh readMeshFile(const std::string& path);
PolygonMesh readMeshFile(const std::string& path, Surface* surface);

// "frame2" < "frame10": digit runs compare by value (the natural order of frame files).
bool naturalLess(const std::string& a, const std::string& b);

// The frame files of a folder in natural order; other files and hidden files are ignored.
// Throws InputError if the folder does not exist or holds no frame file.
std::vector<std::string> listFrameFiles(const std::string& folder);

// Loads every frame, checks that all frames share the vertex count and face list (the error names
// the first offending file and face), rejects NaN/Inf, then validates the reference mesh. The
// sequence's surface is frame 0's (OBJ: vt, vn, usemtl, mtllib; io/obj_surface.h).
MeshSequence loadSequenceFolder(const std::string& folder, const ProgressCallback& progress = {});

}  // namespace sdg
