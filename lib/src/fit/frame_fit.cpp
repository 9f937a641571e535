#include "sparsedg/fit/frame_fit.h"

#include <cmath>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

FrameFit fitFrame(const PoseModel& model, const Positions& frame, const Eigen::VectorXd* start,
                  const WeightFitOptions& options) {
    const Decomposition& d = model.decomposition();
    const int V = static_cast<int>(d.reference.rows());
    if (frame.rows() != V)
        throw InputError("the frame has " + std::to_string(frame.rows()) + " vertices, the decomposition " + std::to_string(V));
    if (start && start->size() != d.componentCount())
        throw ParameterError("the start has " + std::to_string(start->size()) + " weights, the decomposition " +
                             std::to_string(d.componentCount()) + " components");
    // The rigid motion decompose removed from every frame (Kabsch onto frame 0), if any.
    const bool moved = !d.frameMotions.empty();
    const RigidMotion motion = moved ? kabsch(frame, d.normalization.toInput(d.reference)) : RigidMotion{};
    const Positions normalised = d.normalization.toNormalised(moved ? motion.apply(frame) : frame);
    FrameFit result;
    result.start = start ? *start : model.fitWeights(normalised);
    WeightFit fit(model);
    fit.setWholeFrame(normalised);
    result.fit = fit.solve(result.start, options);
    const Positions pose = model.poseNormalised(result.fit.weights, &normalised);
    const Positions startPose = model.poseNormalised(result.start, &normalised);
    const double count = 3.0 * V;
    result.erms = 1000 * std::sqrt((pose - normalised).squaredNorm() / count);
    result.startErms = 1000 * std::sqrt((startPose - normalised).squaredNorm() / count);
    result.pose = d.normalization.toInput(pose);
    if (moved) result.pose = motion.applyInverse(result.pose);
    return result;
}

}  // namespace sdg
