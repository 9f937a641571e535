#pragma once
// How local the components of a decomposition are, by three measures (issue 14): the share of
// elements where a component is non-zero (`support`), the share where its magnitude reaches 1% of
// its own peak (`support_1pct`), and the share of vertices that move by more than 1% of the rest
// mesh's bounding-box diagonal when the component alone is posed at weight 1, as the studio's
// edited pose shows it (`moving_share`). The first two read the components; only the last sees
// what a deformation-gradient component does to the whole mesh through the global solve.
#include <Eigen/Core>
#include <vector>

#include "sparsedg/pose/component_motion.h"  // componentDisplacement, restDiagonal
#include "sparsedg/decompose/decomposition.h"

namespace sdg {

class PoseModel;

// The 1% of the measures' names: of a component's peak magnitude, of the rest mesh's diagonal.
constexpr double kLocalityFraction = 0.01;

// Share of elements (triangles or vertices, not area-weighted) of component k whose magnitude
// (Decomposition::componentMagnitude) is at least `fraction` of the component's peak; 0 for a
// zero component.
double supportAbove(const Decomposition& decomposition, int k, double fraction = kLocalityFraction);

struct LocalityMeasures {
    // Per component.
    std::vector<double> support;      // share of elements where the component is non-zero
    std::vector<double> support1pct;  // share of elements at >= 1% of the component's peak
    std::vector<double> movingShare;  // share of vertices displaced by > 1% of the diagonal
    std::vector<bool> dead;           // no vertex displaced by 1% of the diagonal
    std::vector<double> peakDisplacement;  // largest vertex displacement, share of the diagonal

    // Means over components; the moving share over the live ones only (NaN when all are dead).
    double meanSupport = 0, meanSupport1pct = 0, meanMovingShare = 0;
    int deadCount = 0;
};

// All measures of every component. Poses K + 1 meshes with `model` (a solve each for
// deformation gradients).
LocalityMeasures measureLocality(const PoseModel& model);

}  // namespace sdg
