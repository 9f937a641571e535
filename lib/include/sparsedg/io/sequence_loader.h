#pragma once
// Loading a folder of frames into a MeshSequence, with the validation of METHOD.md section 2.
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"

namespace sdg {

// "frame2" < "frame10": digit runs compare by value.
bool naturalLess(const std::string& a, const std::string& b);

// The mesh files (.obj, .off, .ply) of a folder in natural order; other files are ignored.
// Throws InputError if the folder does not exist or holds no mesh file.
std::vector<std::string> listFrameFiles(const std::string& folder);

// Loads every frame, checks that all frames share the vertex count and face list (the error names
// the first offending file and face), rejects NaN/Inf, then validates the reference mesh.
MeshSequence loadSequenceFolder(const std::string& folder, const ProgressCallback& progress = {});

// Builds a sequence from frames already in memory, with the same checks (names used in messages).
MeshSequence makeSequence(Triangles faces, std::vector<Positions> frames, std::vector<std::string> names);

}  // namespace sdg
