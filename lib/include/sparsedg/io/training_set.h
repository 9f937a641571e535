#pragma once
// Several sequences as one training set (docs/method.md section 2): the inputs, each read by the
// importer registry (io/importer.h), are concatenated in the order given. They must share one
// connectivity; frame 0 of the first is the reference of the set, and each sequence's range
// (name, origin, frames) goes with the set, so that temporal things restart at its first frame.
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/io/importer.h"

namespace sdg {

// The name a sequence read from `path` is shown by: its folder's or file's name.
std::string sequenceName(const std::string& path);

// `parts` one after the other. A part that is itself a set keeps its ranges; any other part
// becomes one range named after origins[i] (the path it was read from). One part without
// ranges is returned as it is (one sequence). Throws InputError naming the origin whose vertex
// count or faces differ from the first part's.
MeshSequence concatenateSequences(std::vector<MeshSequence> parts, const std::vector<std::string>& origins);

// Each path through the importer registry (with the same import options), then
// concatenateSequences (one path: loadSequence).
MeshSequence loadTrainingSet(const std::vector<std::string>& paths, const ProgressCallback& progress = {},
                             const ImportOptions& options = {});

}  // namespace sdg
