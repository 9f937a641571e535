// One component's motion on its own (see the header).
#include "sparsedg/pose/component_motion.h"

#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

Eigen::VectorXd componentDisplacement(const PoseModel& model, int k) {
    const int K = model.decomposition().componentCount();
    if (k < 0 || k >= K) throw ParameterError("component " + std::to_string(k) + " is out of range (0.." + std::to_string(K - 1) + ")");
    Eigen::VectorXd w = Eigen::VectorXd::Zero(K);
    const Positions rest = model.pose(w);
    w(k) = 1.0;
    return (model.pose(w) - rest).rowwise().norm();
}

double restDiagonal(const PoseModel& model) {
    const Positions rest = model.pose(Eigen::VectorXd::Zero(model.decomposition().componentCount()));
    if (rest.rows() == 0) return 0;
    return (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
}

double movedShare(const Eigen::VectorXd& displacement, double threshold) {
    if (displacement.size() == 0) return 0;
    return static_cast<double>((displacement.array() > threshold).count()) / static_cast<double>(displacement.size());
}

}  // namespace sdg
