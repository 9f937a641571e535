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
// the line is the name) and mtllib names (the rest of the line, one file name; the texts are
// the importer's to read). Triangles as triangulate() makes them (fan), so the tables fit
// parseObj's triangles row for row. The polygon sizes are kept when some face has more than 3
// corners and there is something else to keep (vt, vn or usemtl): a file with none of those
// gives an empty Surface, and its exports stay exactly what they were. vt lines that no face
// uses are dropped with the rest when no corner has a vt; normals the same. The text is read
// by the one OBJ parser (io/obj_file.h: parseObjWithSurface, which gives the geometry from the
// same pass), so a file whose geometry is refused fails with the geometry's error.
Surface parseObjSurface(std::string_view text, const std::string& name);

// Reads the texts of the surface's material libraries that lie beside `objPath` (a plain file
// name, no folder part; at most 1 MiB each) into surface.materialLibraries[i].text; libraries
// elsewhere or unreadable keep an empty text (their mtllib line is still written back).
void readMaterialLibraries(Surface& surface, const std::string& objPath);

// Writes a mesh as OBJ atomically (io/atomic_file.h) with its surface: the mtllib lines, v lines
// (full precision, the plain writer's), the vt lines (the shortest digits that read back to the
// same doubles), one vn line per normal slot recomputed from `vertices` (slotNormals), and the
// faces as the input's polygons with the input's corner indices (v/vt/vn, v//vn, v/vt or v as
// the corner had them) and a usemtl line wherever the material changes. Then
// writeMaterialLibraries(next to `path`). An empty surface writes exactly what the plain
// writeObj (io/obj_file.h) writes. Throws Error naming the file.
void writeObj(const std::string& path, const Positions& vertices, const Triangles& faces, const Surface& surface,
              const std::string& comment = {});

// Writes each material library that has a text into `folder` under its name, unless a file of
// that name is there already (an existing .mtl is never overwritten: exported into the input's
// own folder, it is the input's). Returns the paths written.
std::vector<std::string> writeMaterialLibraries(const std::string& folder, const Surface& surface);

}  // namespace sdg
