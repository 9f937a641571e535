#pragma once
// A decomposition as an artist's tools animate a mesh: a rest mesh, blend shapes (morph targets,
// shape keys) added with per-frame weights, and a per-frame rigid transform of the whole mesh.
// What the glTF export writes (sparsedg/gltf/gltf_export.h); this part needs no glTF library.
//
// Frame f of the animation is  motion_f( rest + sum_k weights(f, k) * targets[k].delta )  with
// motion_f(x) = x R^T + t (row vectors, RigidMotion), all in input units.
//
// - Components, vertex method: the targets are the components in input units; the blend is the
//   frame rule's reconstruction itself (pose/frame_reproduction.h), up to rounding.
// - Components, deformation gradients: a reconstruction is not linear in the weights. Each
//   target is the component's pose at weight 1 minus the rest, posed by the edited-pose rule
//   (PoseModel::pose, pose/pose_placement.h: undeformed regions stay in place), so that a
//   shape key alone looks as the studio's Edited pose shows it. Summing them is a linearisation;
//   its cost is `linearisationErms`, the E_rms of the blended frames against the true
//   reconstructions (frame rule).
// - Both: the per-frame motion undoes the frame's stored rigid motion (`--align` or global
//   motion) and moves the blend's centroid onto the reconstruction's (a frame is placed by its
//   centroid, an edited pose by its undeformed regions): the node transform animation of glTF.
// - Components, both methods: a component whose weights go below 0 in some frame is two targets
//   (splitNegativeWeights), so that every weight is >= 0: Blender 3.4.1's glTF importer (Debian
//   12) sets a shape key's range from the first keyframe's weight only and clamps the rest at 0.
// - Frames (the `--animation` export): one target per frame, frame f = rest + target f, the
//   weights held (stepped) from one frame to the next; exact up to float rounding.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/edited_pose.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/core/surface.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

// The frame rate given to a sequence that has none (a folder of OBJ frames): film's 24 fps.
inline constexpr double kDefaultFramesPerSecond = 24.0;

struct BlendShape {
    std::string name;
    Positions delta;      // V x 3, input units
    int negativeOf = -1;  // the target this one is the negation of (splitNegativeWeights), -1: none
};

struct BlendShapeAnimation {
    Triangles faces;
    Surface surface;                     // the decomposition's (core/surface.h): UVs, normal slots, materials
    Positions rest;                      // V x 3, input units
    std::vector<BlendShape> targets;
    Eigen::MatrixXd weights;             // frames x targets
    bool steppedWeights = false;         // each frame's weights held until the next frame
    std::vector<RigidMotion> motions;    // per frame (empty: the mesh does not move)
    double framesPerSecond = kDefaultFramesPerSecond;
    std::string description;             // what the targets are and how exact the frames are
    // E_rms (evaluation/metrics.h: 1000 ||A - A~||_F / sqrt(3 V F), normalised units: the
    // decomposition's longest bounding-box side = 1) of frame() against the reconstruction.
    double linearisationErms = 0.0;
    bool exact = false;                  // frames are the reconstruction up to rounding

    int frameCount() const { return static_cast<int>(weights.rows()); }
    // Whether some frame's motion turns / moves the mesh (what a node animation needs to carry).
    bool rotates() const;
    bool translates() const;
    int targetCount() const { return static_cast<int>(targets.size()); }
    int negativeTargetCount() const;  // targets that are the negation of another
    // The blend of frame f before its motion, and with it (input units and placement).
    Positions blend(int f) const;
    Positions frame(int f) const;
};

// The components as targets (names "component_00", ...; target k is component k), the frames'
// weights, the frame rate given (the sequence's, or kDefaultFramesPerSecond); then
// splitNegativeWeights. Progress stage "export", one step per frame.
BlendShapeAnimation componentBlendShapes(const PoseModel& model, double framesPerSecond,
                                         const ProgressCallback& progress = {});

// Named poses (weights for the model's K components, the studio's pose library) as targets,
// each posed by the edited-pose rule minus the rest; no animation (one frame, all weights 0, so
// nothing to split: a pose's own negative component weights are in its target).
BlendShapeAnimation poseBlendShapes(const PoseModel& model,
                                    const std::vector<std::pair<std::string, Eigen::VectorXd>>& poses);
// The same with each pose's local edits (fit/local_editor.h) on top of its weights.
BlendShapeAnimation poseBlendShapes(const PoseModel& model, const std::vector<std::pair<std::string, EditedPose>>& poses);

// Every target whose weight goes below 0 in some frame gets its negation appended as a target,
// "<name> (negative)" with negativeOf = its index; the target keeps weights max(w, 0), its
// negation takes max(-w, 0). The blend is the same up to rounding (the order of the additions):
// w c = max(w, 0) c + max(-w, 0) (-c) at every frame, and between frames under linear
// interpolation too, since lerp(max(a, 0), max(b, 0)) - lerp(max(-a, 0), max(-b, 0)) = lerp(a, b).
// Targets whose weights are never below 0 stay as they are, in place (target k stays target k).
void splitNegativeWeights(BlendShapeAnimation& animation);

// The reconstructed frames (frame rule) as one target per frame ("frame_0000", ...), stepped.
BlendShapeAnimation frameBlendShapes(const PoseModel& model, double framesPerSecond,
                                     const ProgressCallback& progress = {});

// E_rms of `animation`'s frames against `reconstruction` (input units), in normalised units
// (divided by the normalisation's scale): how linearisationErms is measured.
double blendErms(const BlendShapeAnimation& animation, const std::vector<Positions>& reconstruction,
                 const Normalization& normalization);

}  // namespace sdg
