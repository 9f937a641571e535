#include "sparsedg/pose/frame_reproduction.h"

#include "sparsedg/core/errors.h"

namespace sdg {

bool hasFrameMotions(const Decomposition& d) {
    return d.frameCount() > 0 && d.frameMotions.size() == static_cast<size_t>(d.frameCount());
}

Positions reproduceFrameNormalised(const PoseModel& model, int f, const Positions* frameNormalised) {
    const Decomposition& d = model.decomposition();
    if (f < 0 || f >= d.frameCount())
        throw ParameterError("frame " + std::to_string(f) + " is out of range (0.." + std::to_string(d.frameCount() - 1) + ")");
    // Without motions or sequence a solved pose (no translation of its own) still goes to the
    // reference's centroid (an edited pose's placement, pose_placement.h, is for edits, not
    // frames); displacement poses keep the translation their weights give.
    const Positions* target = hasFrameMotions(d) ? &d.reference
                              : frameNormalised  ? frameNormalised
                              : !d.representation().posesAreDisplacements() ? &d.reference
                                                                            : nullptr;
    return model.poseNormalised(d.solution.weights.row(f).transpose(), target);
}

Positions frameToInput(const Decomposition& d, int f, const Positions& normalised) {
    const Positions input = d.normalization.toInput(normalised);
    return hasFrameMotions(d) ? d.frameMotions.at(static_cast<size_t>(f)).applyInverse(input) : input;
}

Positions reproduceFrame(const PoseModel& model, int f, const Positions* frameNormalised) {
    return frameToInput(model.decomposition(), f, reproduceFrameNormalised(model, f, frameNormalised));
}

std::vector<Positions> reproduceFrames(const PoseModel& model, const ProgressCallback& progress) {
    const int frames = model.decomposition().frameCount();
    std::vector<Positions> out;
    out.reserve(static_cast<size_t>(frames));
    for (int f = 0; f < frames; ++f) {
        out.push_back(reproduceFrame(model, f));
        reportProgress(progress, {"reproducing", f + 1, frames, 0.0, {}});
    }
    return out;
}

}  // namespace sdg
