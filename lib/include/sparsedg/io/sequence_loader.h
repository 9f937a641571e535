#pragma once
// Building a validated MeshSequence (docs/method.md section 2), whatever it was read from, and the
// natural order of frame names. Reading sequences: io/importer.h.
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// "frame2" < "frame10": digit runs compare by value.
bool naturalLess(const std::string& a, const std::string& b);

// Builds a sequence from frames already in memory: checks that all frames share the vertex count,
// rejects NaN/Inf, then validates the reference mesh (names used in messages).
MeshSequence makeSequence(Triangles faces, std::vector<Positions> frames, std::vector<std::string> names);

}  // namespace sdg
