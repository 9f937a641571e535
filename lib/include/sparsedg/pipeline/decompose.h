#pragma once
// The decomposition as users ask for it (CLI, studio, Python, Blender): lambda chosen by
// validation first when the settings ask for it (pipeline/lambda_choice.h), then one
// decomposition (decompose/decomposition.h). The walk goes one way: this file calls the choice,
// the choice calls solveDecomposition per candidate, and the chosen lambda is solved once more.
#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/decompose/decomposition.h"

namespace sdg {

// Geodesics, features and SPLOCS on prepared frames; with LambdaChoice::Validation, lambda is
// chosen first (progress stage "lambda", then the candidates' own stages).
Decomposition decomposePrepared(const PreparedSequence& prepared, const DecompositionSettings& settings,
                                const ProgressCallback& progress = {});

// Runs the pipeline on a loaded sequence. Progress stages: "preprocess", "geodesics",
// "features", "init", "iteration". Throws ParameterError, InputError or Cancelled.
Decomposition decompose(const MeshSequence& sequence, const DecompositionSettings& settings,
                        const ProgressCallback& progress = {});

}  // namespace sdg
