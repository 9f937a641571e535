#pragma once
// The weights of an unseen whole frame given in input units, and its pose: what `sparsedg fit
// --target` does and prints, for every front end (the CLI, the Python module). The frame's rigid
// motion is removed as decompose removed it (Kabsch onto the reference, when the result stored
// frame motions), its weights are fitted in vertex space (WeightFit::setWholeFrame: all
// vertices, the translation free) from a start, and the pose goes back to input units and the
// frame's placement. Errors are evaluate's E_rms (x1000, normalised units, each connected
// component centred on the frame).
#include <Eigen/Core>

#include "sparsedg/core/mesh.h"
#include "sparsedg/fit/weight_fit.h"

namespace sdg {

class PoseModel;

struct FrameFit {
    Eigen::VectorXd start;  // the start weights
    WeightFitResult fit;    // the fitted weights and the solver's counts
    Positions pose;         // the fitted pose, input units, the frame's placement
    double erms = 0;        // of the fitted pose against the frame
    double startErms = 0;   // of the start's pose
};

// `frame`: V x 3 in input units, the decomposition's vertex order (InputError otherwise).
// `start`: the start weights; null: the feature-space least-squares fit (PoseModel::fitWeights).
FrameFit fitFrame(const PoseModel& model, const Positions& frame, const Eigen::VectorXd* start,
                  const WeightFitOptions& options = {});

}  // namespace sdg
