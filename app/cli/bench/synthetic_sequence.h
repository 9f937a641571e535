#pragma once
// sparsedg bench --synthetic: a deforming grid of a given size, for timing at any scale.
#include "sparsedg/core/mesh.h"

namespace sdg::cli::bench {

// A grid of T triangles (2 per cell, plus ears on its boundary edges to hit T exactly) in
// [0,1] x [0,h], F frames of smooth random local bumps (height and a little twist), frame 0 flat.
MeshSequence syntheticSequence(int triangles, int frames, unsigned seed = 1);

}  // namespace sdg::cli::bench
