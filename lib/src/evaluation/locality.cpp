// Locality measures of a decomposition's components (see the header).
#include "sparsedg/evaluation/locality.h"

#include <cmath>
#include <limits>

#include "sparsedg/core/errors.h"
#include "sparsedg/pose/component_motion.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

double supportAbove(const Decomposition& decomposition, int k, double fraction) {
    const Eigen::VectorXd m = decomposition.componentMagnitude(k);
    if (m.size() == 0) return 0;
    const double peak = m.maxCoeff();
    if (!(peak > 0)) return 0;
    return static_cast<double>((m.array() >= fraction * peak).count()) / static_cast<double>(m.size());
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
        const double share = movedShare(displacement, threshold);
        const bool moved = share > 0;
        m.movingShare.push_back(share);
        m.dead.push_back(!moved);
        m.peakDisplacement.push_back(displacement.size() && diagonal > 0 ? displacement.maxCoeff() / diagonal : 0.0);
        m.meanSupport += m.support.back();
        m.meanSupport1pct += m.support1pct.back();
        if (!moved) {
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
