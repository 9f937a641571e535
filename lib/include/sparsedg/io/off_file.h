#pragma once
// The strict OFF parser: positions and faces exactly as written (no reordering, no dropped
// lines); any problem is an InputError naming the file and line.
#include <string>
#include <string_view>

#include "sparsedg/io/polygon_mesh.h"

namespace sdg {

// "OFF", the counts (on the header line or the next), the vertices, then the faces (each may end
// with a colour of 3 or 4 numbers); comments from '#'. `name` is used in error messages only.
PolygonMesh parseOff(std::string_view text, const std::string& name);

}  // namespace sdg
