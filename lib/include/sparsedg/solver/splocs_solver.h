#pragma once
// The SPLOCS solver (Neumann et al. 2013), docs/method.md section 5, for any block size
// (3: vertex displacements, 9: deformation-gradient features).
#include <Eigen/Core>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/solver/splocs_params.h"

namespace sdg {

// X: F x (blockSize * elements), row = frame. Progress: stage "init" per component, stage
// "iteration" per outer iteration with the objective. Throws Cancelled if the callback says stop.
// `adjacency` (which elements touch) is needed by params.connectedSupports only.
SplocsResult solveSplocs(const Eigen::MatrixXd& X, int blockSize, const ElementDistances& distances,
                         const SplocsParams& params, const ProgressCallback& progress = {},
                         const ElementAdjacency* adjacency = nullptr);

}  // namespace sdg
