#pragma once
// How local a one-vertex drag is: the user pulls a vertex of the rest pose by a share of the
// bounding-box diagonal (WeightFit with one handle, the settled pose PoseModel::pose) and looks
// at what happened far from it. Two things can happen there: the far part is carried along
// rigidly (a limb following its foot: it moves, but keeps its shape) or it deforms (what a user
// did not ask for). Both are counted, apart:
//   far deformed share: of the edges whose midpoint lies farther than farShare x diagonal from
//     the handle at rest (Euclidean), those whose length changes by more than lengthTolerance
//     (relative) or whose dihedral angle changes by more than dihedralToleranceDegrees;
//   far moved share: of the vertices that far, those displaced by more than movedShare x diagonal;
//   handle error: the handle's distance to its target over the diagonal;
//   weights changed: how many weights moved by more than weightChange.
// measureDragLocality reports each drag and the medians over `drags` seeded random drags
// (vertices uniform, directions uniform on the sphere).
#include <Eigen/Core>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/fit/weight_fit.h"

namespace sdg {

class PoseModel;

struct DragLocalitySettings {
    int drags = 8;
    unsigned seed = 1;
    double dragShare = 0.05;  // how far the handle is pulled, share of the diagonal
    double farShare = 0.3;    // "far": farther than this share of the diagonal from the handle
    double lengthTolerance = 0.01;
    double dihedralToleranceDegrees = 2.0;
    double movedShare = 0.01;
    double weightChange = 0.05;
};

struct DragOutcome {
    int vertex = -1;
    double farDeformedShare = 0;  // NaN when no edge is that far
    double farMovedShare = 0;     // NaN when no vertex is that far
    double handleError = 0;       // share of the diagonal
    int weightsChanged = 0;
    double componentShare = 0;    // local edits: LocalEditFit::componentShare; NaN for the weights alone
    double falloff = 0;           // the drag's reach (share of the diagonal; 0: the weights alone)
};

struct DragLocality {
    std::vector<DragOutcome> drags;
    double medianFarDeformedShare = 0, medianFarMovedShare = 0, medianHandleError = 0, medianWeightsChanged = 0;
    double medianComponentShare = 0;  // NaN for the weights alone
    double medianFalloff = 0;         // of the drags' reaches
};

// The far measures of one pose against the rest: `rest` and `pose` in one placement and unit,
// `diagonal` the rest's bounding-box diagonal; `target` the handle's target (for the error).
// The weight count is left 0 (no weights here).
DragOutcome measureDragOutcome(const Positions& rest, const Positions& pose, const Triangles& faces, int handle,
                               const Eigen::RowVector3d& target, double diagonal, const DragLocalitySettings& settings = {});

// `drags` drags of the model's rest pose, each fitted from weights 0 with `fit` options
// (handleFitOptions() by default: what `sparsedg fit --handles` and the studio's drag use).
// falloff > 0: each drag is a local edit of that radius (fit/local_editor.h, `fit --falloff`);
// kDataFalloff (fit/handle_defaults.h): a local edit whose radius is the data's reach of the
// dragged vertex (fit/data_reach.h); the weights changed are then the edit's changes. 0: the
// weights alone.
DragLocality measureDragLocality(const PoseModel& model, const DragLocalitySettings& settings = {},
                                 const WeightFitOptions& fit = handleFitOptions(), double falloff = 0);

}  // namespace sdg
