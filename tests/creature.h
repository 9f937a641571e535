#pragma once
// A procedural articulated creature with known parts, for planted locality tests (issue 14): a
// box body with four legs of different lengths (hip and knee each), a neck (one joint) and a long
// tail (two joints), extruded from patches of the body's surface so that the mesh is one closed
// manifold. Each joint bends smoothly (partial rotation over a blend zone around it) with its own
// time curve; the front-left and back-right hips are partly correlated (a trot), the tail's
// first joint follows the front-left hip in part; the whole creature translates.
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg::test {

struct Creature {
    MeshSequence sequence;               // frame 0 is the rest pose (every joint straight)
    std::vector<int> part;               // per vertex: index into partNames (0 = body)
    std::vector<std::string> partNames;  // "body", "front-left leg", ..., "neck", "tail"
    int jointCount = 0;                  // 11
    int partCount() const { return static_cast<int>(partNames.size()); }
};

// `frames` frames (frame 0 the rest pose); about 3,700 vertices.
Creature makeCreature(int frames = 80);

// Writes frame_0000.obj ... and parts.txt (one part index per vertex line, names in a header
// comment) into `folder` (created if missing).
void writeCreature(const Creature& creature, const std::string& folder);

}  // namespace sdg::test
