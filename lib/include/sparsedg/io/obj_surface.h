#pragma once
// An OBJ file's surface attributes (core/surface.h): reading them from the reference frame of an
// OBJ sequence, and writing a pose back with them. Every OBJ the core and the applications write
// from a result (sparsedg reconstruct, export --animation and --components, fit, convert, the
// pose library, the studio's Export Pose and Export Animation) goes through writeObj below.
#include <string>
#include <string_view>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/surface.h"

namespace sdg {

// What the OBJ text says beyond positions and faces (the geometry is parseObj's, io/obj_file.h):
// vt lines (u [v [w]], finite; w dropped), each face corner's vt and vn index (v/vt, v//vn,
// v/vt/vn; negative indices relative to the lines so far; 0 or out of range is an InputError
// naming the line), the number of vn lines (each 3 finite numbers), usemtl groups (the rest of
// the line is the name), mtllib names (the rest of the line, one file name; the texts are
// the importer's to read) and the o, g and s lines (each before the face it preceded). Triangles as triangulate() makes them (fan), so the tables fit
// parseObj's triangles row for row. The polygon sizes are kept when some face has more than 3
// corners and there is something else to keep (vt, vn, usemtl, mtllib, o, g or s): a file with none of those
// gives an empty Surface, and its exports stay exactly what they were. vt lines that no face
// uses are dropped with the rest when no corner has a vt; normals the same. The text is read
// by the one OBJ parser (io/obj_file.h: parseObjWithSurface, which gives the geometry from the
// same pass), so a file whose geometry is refused fails with the geometry's error.
Surface parseObjSurface(std::string_view text, const std::string& name);

// Reads the texts of the surface's material libraries that lie beside `objPath` (a plain file
// name, no folder part; at most 1 MiB each) into surface.materialLibraries[i].text, and their
// folder (absolute) into .folder; libraries elsewhere or unreadable keep an empty text and
// folder (their mtllib line is still written back).
void readMaterialLibraries(Surface& surface, const std::string& objPath);

// Writes a mesh as OBJ atomically (io/atomic_file.h) with its surface: the mtllib lines, v lines
// (full precision, the plain writer's), the vt lines (the shortest digits that read back to the
// same doubles), one vn line per normal slot recomputed from `vertices` (slotNormals), and the
// faces as the input's polygons with the input's corner indices (v/vt/vn, v//vn, v/vt or v as
// the corner had them), the input's o, g and s lines where they stood and a usemtl line wherever
// the material changes (and after each o or g line). The material libraries and their textures
// are written first (writeMaterialLibraries, next to `path`), the mtllib lines name them. An empty surface writes exactly what the plain
// writeObj (io/obj_file.h) writes. Throws Error naming the file.
void writeObj(const std::string& path, const Positions& vertices, const Triangles& faces, const Surface& surface,
              const std::string& comment = {});

// Writes each material library that has a text into `folder`, with the textures it names copied
// beside it (io/material_textures.h: copyTextures), and returns the names the OBJ's mtllib lines
// give them, one per library. Nothing is overwritten: a library already there with the same text
// is used as it is; one with another text keeps its place and the copy takes a free name
// ("tube-2.mtl"), except the input's own .mtl (exported into the input's folder), which stays
// and is named. The paths written are appended to `written`.
std::vector<std::string> writeMaterialLibraries(const std::string& folder, const Surface& surface,
                                                std::vector<std::string>* written = nullptr);

}  // namespace sdg
