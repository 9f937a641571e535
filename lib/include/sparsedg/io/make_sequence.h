#pragma once
// Building a validated MeshSequence (docs/method.md section 2) from frames in memory, whatever
// they were read from: every importer ends here. Reading sequences: io/importer.h.
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// Builds a sequence from frames already in memory: checks that all frames share the vertex count,
// rejects NaN/Inf, then validates the reference mesh (names used in messages).
MeshSequence makeSequence(Triangles faces, std::vector<Positions> frames, std::vector<std::string> names);

}  // namespace sdg
