// Locality above the noise floor (see the header).
#include "sparsedg/evaluation/noise_locality.h"

#include <algorithm>
#include <limits>

#include "sparsedg/core/errors.h"
#include "sparsedg/evaluation/locality.h"  // kLocalityFraction
#include "sparsedg/geometry/triangle_quality.h"
#include "sparsedg/pose/component_motion.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

NoiseLocality measureLocalityAboveNoise(const PoseModel& model, const NoiseFloor& features, const NoiseFloor& vertices) {
    const Decomposition& d = model.decomposition();
    const int K = d.componentCount(), n = d.elementCount();
    const int V = static_cast<int>(d.reference.rows());
    if (!features.empty() && features.elementCount() != n)
        throw ParameterError("the feature noise floor has " + std::to_string(features.elementCount()) + " elements, the decomposition " +
                             std::to_string(n));
    if (!vertices.empty() && vertices.elementCount() != V)
        throw ParameterError("the vertex noise floor has " + std::to_string(vertices.elementCount()) + " vertices, the mesh " +
                             std::to_string(V));
    const Eigen::VectorXd elementNoise = features.empty() ? Eigen::VectorXd::Zero(n) : features.noise;
    const Eigen::VectorXd elementMotion = features.empty() ? Eigen::VectorXd::Zero(n) : features.motion;
    const Eigen::VectorXd vertexNoise = vertices.empty() ? Eigen::VectorXd::Zero(V) : vertices.noise;
    std::vector<bool> sliver(static_cast<size_t>(n), false);
    if (d.representation().elementsAreTriangles()) {
        const Eigen::VectorXd q = triangleQualities(d.reference, d.faces);
        for (int i = 0; i < n; ++i) sliver[static_cast<size_t>(i)] = q(i) < kSliverQuality;
    }
    const double moveThreshold = kLocalityFraction * restDiagonal(model);
    NoiseLocality m;
    int live = 0;
    double movingSum = 0;
    for (int k = 0; k < K; ++k) {
        const Eigen::VectorXd magnitude = d.componentMagnitude(k);
        const double peak = n ? magnitude.maxCoeff() : 0.0;
        int above = 0, inSupport = 0, below = 0, slivers = 0, still = 0, moving = 0;
        for (int i = 0; peak > 0 && i < n; ++i) {
            const double c = magnitude(i);
            if (c < kLocalityFraction * peak) continue;
            ++inSupport;
            if (c >= elementNoise(i)) ++above;
            if (c < elementNoise(i)) ++below;
            else if (sliver[static_cast<size_t>(i)]) ++slivers;
            else if (elementMotion(i) < kNoisyMotion * elementNoise(i)) ++still;
            else ++moving;
        }
        const double total = inSupport ? inSupport : 1.0;
        m.support1pct.push_back(n ? static_cast<double>(above) / n : 0.0);
        m.belowNoise.push_back(below / total);
        m.onSlivers.push_back(slivers / total);
        m.onStill.push_back(still / total);
        m.onMoving.push_back(moving / total);
        const Eigen::VectorXd displacement = componentDisplacement(model, k);
        int movedAbove = 0;
        bool moved = false;
        for (int v = 0; v < displacement.size(); ++v) {
            if (displacement(v) > moveThreshold) moved = true;
            if (displacement(v) > std::max(moveThreshold, vertexNoise(v))) ++movedAbove;
        }
        const double share = displacement.size() ? static_cast<double>(movedAbove) / displacement.size() : 0.0;
        m.movingShare.push_back(share);
        if (moved) {
            ++live;
            movingSum += share;
        }
        m.meanSupport1pct += m.support1pct.back();
        m.meanBelowNoise += m.belowNoise.back();
        m.meanOnSlivers += m.onSlivers.back();
        m.meanOnStill += m.onStill.back();
        m.meanOnMoving += m.onMoving.back();
    }
    if (K > 0) {
        m.meanSupport1pct /= K;
        m.meanBelowNoise /= K;
        m.meanOnSlivers /= K;
        m.meanOnStill /= K;
        m.meanOnMoving /= K;
    }
    m.meanMovingShare = live > 0 ? movingSum / live : std::numeric_limits<double>::quiet_NaN();
    return m;
}

}  // namespace sdg
