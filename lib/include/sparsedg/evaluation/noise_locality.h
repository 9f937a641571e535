#pragma once
// Locality that reads true on noisy data (issue 31): support_1pct and the moving share of
// evaluation/locality.h counted above the data's own noise floor (evaluation/noise_floor.h) where
// that floor is above the 1% threshold, and where a component's support lies: on elements where
// it is within the jitter, on slivers, on elements the data barely moves (a still part's
// residual), or on elements that move.
#include <vector>

#include "sparsedg/evaluation/noise_floor.h"

namespace sdg {

class PoseModel;

// Triangles below this reference quality (triangleQualities) count as slivers here: noise
// enters their gradients 1 / quality times as strongly as an equilateral's of the same area,
// 3 times and more below it (the sliver guard replaces those below 0.1).
constexpr double kSliverQuality = 0.3;

struct NoiseLocality {
    // Per component: share of elements whose magnitude is at least max(1% of the component's peak,
    // the element's feature noise floor); share of vertices the component alone at weight 1 moves
    // by more than max(1% of the diagonal, the vertex's noise floor).
    std::vector<double> support1pct, movingShare;
    // Per component, shares of its support_1pct elements (>= 1% of its peak; they sum to 1, all 0
    // for a zero component), in this order of precedence: its magnitude is below the element's
    // noise floor; a sliver (triangles only); the data's motion there is less than kNoisyMotion
    // noise floors (still); the rest, elements that move.
    std::vector<double> belowNoise, onSlivers, onStill, onMoving;
    // Means over components; the moving share over the components that move some vertex by 1% of
    // the diagonal (those measureLocality counts as live; NaN when none).
    double meanSupport1pct = 0, meanMovingShare = 0;
    double meanBelowNoise = 0, meanOnSlivers = 0, meanOnStill = 0, meanOnMoving = 0;
};

// `features`: the noise floor of the decomposition's features (featureNoiseFloor on its
// prepared frames, one value per element); `vertices`: that of its vertices in input units
// (vertexNoiseFloor). An empty floor counts as 0 everywhere (the plain 1% measures).
NoiseLocality measureLocalityAboveNoise(const PoseModel& model, const NoiseFloor& features, const NoiseFloor& vertices);

}  // namespace sdg
