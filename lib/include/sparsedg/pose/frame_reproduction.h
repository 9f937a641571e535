#pragma once
// How a decomposition reproduces one of its frames from that frame's own weights: the one rule
// that the studio's view and every animation export (CLI and studio) follow.
//
//  1. The pose from frame f's weights, in the decomposition's (normalised, aligned) space.
//  2. Placed at the centroid of the frame it reproduces, as the held-out protocol does
//     (docs/method.md sections 7, 8): deformation gradients carry no translation, and each
//     connected component is translated onto the target's centroid.
//     - Frame motions stored (rigid alignment, `--align`, or global motion): the aligned frames
//       all share frame 0's centroid (the stored motion maps a frame's centroid onto frame 0's,
//       also when its rotation is the dominant part's), so the target is the reference. Exact,
//       and the sequence is not needed: a saved result reproduces the same bits as the studio
//       with its sequence open.
//     - No motions: the sequence's frame f when it is known, else the reference's centroid
//       (deformation gradients; vertex poses keep the translation their weights give).
//  3. In input units and, when motions were stored, in the input placement: the frame's rigid
//     motion is undone whether it was removed for global motion or by `--align` alone (alignment
//     removes the motion from what is decomposed, not from what is reproduced).
// Edited poses (PoseModel::pose) are not frames: their undeformed regions stay where they are in
// the reference (pose_placement.h).
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

// Whether the decomposition stored a rigid motion for every frame.
bool hasFrameMotions(const Decomposition& decomposition);

// Steps 1 and 2, in the decomposition's space. `frameNormalised` is frame f of the sequence in
// that space (PreparedSequence::frames[f]), or null when the sequence is not known.
Positions reproduceFrameNormalised(const PoseModel& model, int f, const Positions* frameNormalised = nullptr);

// Step 3: from the decomposition's space to input units and placement.
Positions frameToInput(const Decomposition& decomposition, int f, const Positions& normalised);

// Steps 1 to 3.
Positions reproduceFrame(const PoseModel& model, int f, const Positions* frameNormalised = nullptr);

// Every frame in order, steps 1 to 3, without the sequence (stage "reproducing", one step per frame).
std::vector<Positions> reproduceFrames(const PoseModel& model, const ProgressCallback& progress = {});

}  // namespace sdg
