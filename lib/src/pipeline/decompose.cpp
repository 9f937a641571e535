#include "sparsedg/pipeline/decompose.h"

#include <utility>

#include "sparsedg/core/thread_scope.h"
#include "sparsedg/pipeline/lambda_choice.h"

namespace sdg {

Decomposition decomposePrepared(const PreparedSequence& prepared, const DecompositionSettings& settings,
                                const ProgressCallback& progress) {
    if (settings.lambdaChoice != LambdaChoice::Validation) return solveDecomposition(prepared, settings, progress);
    ThreadScope threads(settings.threads);  // the candidates' fits too
    LambdaChoiceReport choice = chooseLambda(prepared, settings, progress);
    DecompositionSettings chosen = settings;
    chosen.lambdaChoice = LambdaChoice::Fixed;
    chosen.solver.lambda = choice.chosenLambda();
    Decomposition result = solveDecomposition(prepared, chosen, progress);
    result.settings.lambdaChoice = LambdaChoice::Validation;  // the result says how lambda came about
    result.lambdaChoice = std::move(choice);
    return result;
}

Decomposition decompose(const MeshSequence& sequence, const DecompositionSettings& settings,
                        const ProgressCallback& progress) {
    reportProgress(progress, {"preprocess", 1, 1, 0.0, {}});
    return decomposePrepared(prepareSequence(sequence, settings), settings, progress);
}

}  // namespace sdg
