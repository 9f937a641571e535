#pragma once
// The strict OBJ parser, the one reading of an OBJ file: positions and faces exactly as written (no
// reordering, no dropped lines), and on request what it says about its surface in the same pass
// (io/obj_surface.h); any problem is an InputError naming the file and line. And the plain OBJ
// writer.
#include <string>
#include <string_view>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/io/polygon_mesh.h"

namespace sdg {

// `name` is used in error messages only. v lines of 3 coordinates (or 4, or 7 with colours; only
// x y z are kept), f lines of "v", "v/vt", "v/vt/vn" or "v//vn" corners (negative indices relative
// to the vertices so far), vt, vn, vp, g, o, s, usemtl and mtllib lines (read over), comments from
// '#'; any other line is an error.
PolygonMesh parseObj(std::string_view text, const std::string& name);

// The same, and `*surface` what the text says beyond positions and faces (as parseObjSurface,
// io/obj_surface.h, describes it), both from one pass over the text. The geometry's errors come
// first wherever they are in the file, then the surface's; `*surface` is set only on success.
PolygonMesh parseObjWithSurface(std::string_view text, const std::string& name, Surface* surface);

// The extension of the OBJ files the core and the applications write.
inline constexpr const char* kObjExtension = ".obj";

// Writes an OBJ atomically (io/atomic_file.h). Full double precision.
void writeObj(const std::string& path, const Positions& vertices, const Triangles& faces,
              const std::string& comment = {});

// "stem_0007.obj": item `index` of `count`, numbered with at least 4 digits (more when `count`
// needs them) so that the names of an exported sequence sort in order.
std::string numberedObjName(const std::string& stem, int index, int count);

}  // namespace sdg
