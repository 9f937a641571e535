#pragma once
// The strict PLY parser (ASCII and binary little-endian): the vertex element's x, y, z and the face
// element's vertex_indices exactly as written, every other element and property read over and
// checked; any problem is an InputError naming the file and the line or element.
#include <string>
#include <string_view>

#include "sparsedg/io/polygon_mesh.h"

namespace sdg {

// `name` is used in error messages only.
PolygonMesh parsePly(std::string_view text, const std::string& name);

}  // namespace sdg
