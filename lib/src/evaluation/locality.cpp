// Locality measures of a decomposition's components (see the header).
#include "sparsedg/evaluation/locality.h"

#include <cmath>
#include <limits>

#include "sparsedg/core/errors.h"
#include "sparsedg/model/pose_model.h"

namespace sdg {

double supportAbove(const Decomposition& decomposition, int k, double fraction) {
    const Eigen::VectorXd m = decomposition.componentMagnitude(k);
    if (m.size() == 0) return 0;
    const double peak = m.maxCoeff();
    if (!(peak > 0)) return 0;
    return static_cast<double>((m.array() >= fraction * peak).count()) / static_cast<double>(m.size());
}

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

LocalityMeasures measureLocality(const PoseModel& model) {
    const Decomposition& d = model.decomposition();
    const int K = d.componentCount();
    LocalityMeasures m;
    const double diagonal = restDiagonal(model);
    const double threshold = kLocalityFraction * diagonal;
    int live = 0;
    double movingSum = 0;
    for (int k = 0; k < K; ++k) {
        m.support.push_back(d.supportShare(k));
        m.support1pct.push_back(supportAbove(d, k));
        const Eigen::VectorXd displacement = componentDisplacement(model, k);
        const Eigen::Index moved = (displacement.array() > threshold).count();
        const double share = displacement.size() ? static_cast<double>(moved) / static_cast<double>(displacement.size()) : 0.0;
        m.movingShare.push_back(share);
        m.dead.push_back(moved == 0);
        m.peakDisplacement.push_back(displacement.size() && diagonal > 0 ? displacement.maxCoeff() / diagonal : 0.0);
        m.meanSupport += m.support.back();
        m.meanSupport1pct += m.support1pct.back();
        if (moved == 0) {
            ++m.deadCount;
        } else {
            ++live;
            movingSum += share;
        }
    }
    if (K > 0) {
        m.meanSupport /= K;
        m.meanSupport1pct /= K;
    }
    m.meanMovingShare = live > 0 ? movingSum / live : std::numeric_limits<double>::quiet_NaN();
    return m;
}

}  // namespace sdg
