#include "sparsedg/io/blend_shape_animation.h"

#include <algorithm>

#include "sparsedg/core/errors.h"
#include "sparsedg/evaluation/metrics.h"
#include "sparsedg/pose/frame_reproduction.h"
#include "sparsedg/fit/local_editor.h"

namespace sdg {

namespace {

// "component_00", "frame_0000": zero-padded to the widest index, like numberedObjName.
std::string numberedName(const std::string& stem, int index, int count, size_t minimumDigits) {
    const size_t digits = std::max(minimumDigits, std::to_string(std::max(0, count - 1)).size());
    std::string number = std::to_string(index);
    number.insert(0, digits - std::min(digits, number.size()), '0');
    return stem + "_" + number;
}

std::vector<Positions> scaled(const std::vector<Positions>& frames, double factor) {
    std::vector<Positions> out;
    out.reserve(frames.size());
    for (const Positions& p : frames) out.push_back(p * factor);
    return out;
}

}  // namespace

Positions BlendShapeAnimation::blend(int f) const {
    if (f < 0 || f >= frameCount())
        throw ParameterError("frame " + std::to_string(f) + " is out of range (0.." + std::to_string(frameCount() - 1) + ")");
    Positions p = rest;
    for (int k = 0; k < targetCount(); ++k)
        if (weights(f, k) != 0.0) p += weights(f, k) * targets[static_cast<size_t>(k)].delta;
    return p;
}

int BlendShapeAnimation::negativeTargetCount() const {
    return static_cast<int>(std::count_if(targets.begin(), targets.end(), [](const BlendShape& t) { return t.negativeOf >= 0; }));
}

void splitNegativeWeights(BlendShapeAnimation& a) {
    const int K = a.targetCount();
    if (a.weights.cols() != K) throw ParameterError("the weights do not match the blend shapes");
    for (int k = 0; k < K; ++k) {
        if (a.frameCount() == 0 || !(a.weights.col(k).minCoeff() < 0.0)) continue;
        const BlendShape& positive = a.targets[static_cast<size_t>(k)];
        BlendShape negative{positive.name + " (negative)", -positive.delta, k};
        a.targets.push_back(std::move(negative));
        const Eigen::VectorXd w = a.weights.col(k);
        a.weights.conservativeResize(Eigen::NoChange, a.weights.cols() + 1);
        a.weights.col(k) = w.cwiseMax(0.0);
        a.weights.col(a.weights.cols() - 1) = (-w).cwiseMax(0.0);
    }
}

bool BlendShapeAnimation::rotates() const {
    return std::any_of(motions.begin(), motions.end(), [](const RigidMotion& m) { return !m.rotation.isIdentity(0.0); });
}

bool BlendShapeAnimation::translates() const {
    return std::any_of(motions.begin(), motions.end(), [](const RigidMotion& m) { return !m.translation.isZero(0.0); });
}

Positions BlendShapeAnimation::frame(int f) const {
    const Positions p = blend(f);
    return motions.empty() ? p : motions.at(static_cast<size_t>(f)).apply(p);
}

double blendErms(const BlendShapeAnimation& animation, const std::vector<Positions>& reconstruction,
                 const Normalization& normalization) {
    std::vector<Positions> frames;
    frames.reserve(static_cast<size_t>(animation.frameCount()));
    for (int f = 0; f < animation.frameCount(); ++f) frames.push_back(animation.frame(f));
    return ermsError(scaled(reconstruction, 1.0 / normalization.scale), scaled(frames, 1.0 / normalization.scale));
}

BlendShapeAnimation componentBlendShapes(const PoseModel& model, double framesPerSecond, const ProgressCallback& progress) {
    const Decomposition& d = model.decomposition();
    if (!(framesPerSecond > 0)) throw ParameterError("the frame rate must be positive, got " + std::to_string(framesPerSecond));
    const int K = d.componentCount(), F = d.frameCount();
    const Eigen::Index V = d.reference.rows();
    BlendShapeAnimation a;
    a.faces = d.faces;
    a.surface = d.surface;
    a.rest = d.normalization.toInput(d.reference);
    a.weights = d.solution.weights;
    a.framesPerSecond = framesPerSecond;
    for (int k = 0; k < K; ++k) {
        BlendShape target{numberedName("component", k, K, 2), {}};
        if (d.representation().posesAreDisplacements()) {
            const Eigen::RowVectorXd c = d.solution.components.row(k);
            target.delta = Eigen::Map<const Positions>(c.data(), V, 3) * d.normalization.scale;
        } else {
            Eigen::VectorXd w = Eigen::VectorXd::Zero(K);
            w(k) = 1.0;
            target.delta = model.pose(w) - a.rest;
        }
        a.targets.push_back(std::move(target));
    }
    splitNegativeWeights(a);

    // Per frame: the reconstruction by the frame rule, and the motion that takes the blend there
    // rigidly (the stored frame motion undone, the centroid moved onto the reconstruction's).
    std::vector<Positions> reconstruction;
    reconstruction.reserve(static_cast<size_t>(F));
    const bool frameMotions = hasFrameMotions(d);
    bool moves = frameMotions;
    a.motions.resize(static_cast<size_t>(F));
    for (int f = 0; f < F; ++f) {
        const Positions normalised = reproduceFrameNormalised(model, f);
        const Positions aligned = d.normalization.toInput(normalised);
        const Eigen::RowVector3d shift = aligned.colwise().mean() - a.blend(f).colwise().mean();
        RigidMotion& m = a.motions[static_cast<size_t>(f)];
        if (frameMotions) {
            // x_out = ((x + shift) - t) R: the inverse of x_aligned = x R^T + t after the shift.
            const RigidMotion& stored = d.frameMotions[static_cast<size_t>(f)];
            m.rotation = stored.rotation.transpose();
            m.translation = (shift - stored.translation) * stored.rotation;
        } else {
            m.translation = shift;
        }
        if (shift.norm() > 1e-9 * d.normalization.scale) moves = true;
        reconstruction.push_back(frameToInput(d, f, normalised));
        reportProgress(progress, {"export", f + 1, F, 0.0, {}});
    }
    if (!moves) a.motions.clear();

    a.exact = d.representation().posesAreDisplacements();  // morph targets are exact for displacements
    a.linearisationErms = blendErms(a, reconstruction, d.normalization);
    a.description = a.exact
        ? "SparseDG vertex components as morph targets (input units); frames = rest + weighted targets, "
          "exact"
        : "SparseDG deformation-gradient components linearised as morph targets: target k = the pose at "
          "weight 1 of component k alone (edited-pose placement) minus the rest; the frames' blend is a "
          "linearisation of the deformation-gradient reconstruction, E_rms " +
              std::to_string(a.linearisationErms) + " (normalised units) against it";
    if (a.negativeTargetCount() > 0)
        a.description += "; each component whose weights go below 0 is two targets, \"<name>\" with weights "
                         "max(w, 0) and \"<name> (negative)\" = its negation with weights max(-w, 0) "
                         "(asset.extras.sparsedg.negative_targets), the same blend with every weight >= 0";
    if (!a.motions.empty())
        a.description += frameMotions ? "; the node's animated translation and rotation carry each frame's rigid motion"
                                      : "; the node's animated translation places each frame's centroid";
    return a;
}

BlendShapeAnimation poseBlendShapes(const PoseModel& model,
                                    const std::vector<std::pair<std::string, Eigen::VectorXd>>& poses) {
    std::vector<std::pair<std::string, EditedPose>> edited;
    for (const auto& [name, w] : poses) edited.emplace_back(name, EditedPose{w, {}});
    return poseBlendShapes(model, edited);
}

BlendShapeAnimation poseBlendShapes(const PoseModel& model, const std::vector<std::pair<std::string, EditedPose>>& poses) {
    const Decomposition& d = model.decomposition();
    BlendShapeAnimation a;
    a.faces = d.faces;
    a.surface = d.surface;
    a.rest = d.normalization.toInput(d.reference);
    const LocalEditor editor(model);
    for (const auto& [name, pose] : poses) {
        if (pose.weights.size() != d.componentCount())
            throw ParameterError("pose " + name + " has " + std::to_string(pose.weights.size()) + " weights, the decomposition " +
                                 std::to_string(d.componentCount()) + " components");
        a.targets.push_back({name, editor.pose(pose) - a.rest});
    }
    a.weights = Eigen::MatrixXd::Zero(1, static_cast<Eigen::Index>(poses.size()));
    a.exact = d.representation().posesAreDisplacements();  // morph targets are exact for displacements
    a.description = "SparseDG pose library as morph targets: target = the pose (edited-pose placement) minus the rest";
    return a;
}

BlendShapeAnimation frameBlendShapes(const PoseModel& model, double framesPerSecond, const ProgressCallback& progress) {
    const Decomposition& d = model.decomposition();
    if (!(framesPerSecond > 0)) throw ParameterError("the frame rate must be positive, got " + std::to_string(framesPerSecond));
    const int F = d.frameCount();
    BlendShapeAnimation a;
    a.faces = d.faces;
    a.surface = d.surface;
    a.rest = d.normalization.toInput(d.reference);
    a.framesPerSecond = framesPerSecond;
    a.steppedWeights = true;
    a.weights = Eigen::MatrixXd::Identity(F, F);
    std::vector<Positions> reconstruction;
    reconstruction.reserve(static_cast<size_t>(F));
    for (int f = 0; f < F; ++f) {
        reconstruction.push_back(reproduceFrame(model, f));
        a.targets.push_back({numberedName("frame", f, F, 4), reconstruction.back() - a.rest});
        reportProgress(progress, {"export", f + 1, F, 0.0, {}});
    }
    a.exact = true;
    a.linearisationErms = blendErms(a, reconstruction, d.normalization);
    a.description = "SparseDG reconstructed animation: one morph target per frame (frame = rest + its target, "
                    "stepped weights), exact";
    return a;
}

}  // namespace sdg
