#pragma once
// Welding the vertices that file formats split at UV or normal seams (and per material), so
// that an imported animation has one connectivity over one set of vertices.
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

struct WeldedFrames {
    Triangles faces;
    std::vector<Positions> frames;
    std::vector<int> newIndexOf;  // per input vertex: its welded vertex, -1 if no triangle used it
    std::vector<int> keptFaces;   // per output triangle, the input triangle it is
    int collapsedFaces = 0;       // triangles with two corners welded together, dropped
};

// Merges vertices that lie within `tolerance` of each other in EVERY frame (a seam's copies move
// together; vertices that only touch at rest stay apart), keeps the first of each group in input
// order, drops vertices no triangle uses and triangles whose corners collapse. All frames must
// have the same vertex count. Every coordinate of every frame must be finite (InputError naming
// the frame and vertex, checked before any grid arithmetic); `tolerance` finite and > 0
// (ParameterError). Any finite coordinates work: cell indices are clamped, never overflow.
WeldedFrames weldCoincidentVertices(const Triangles& faces, const std::vector<Positions>& frames, double tolerance);

}  // namespace sdg
