#include "sparsedg/pipeline/decompose.h"

#include <utility>

#include "sparsedg/core/thread_scope.h"
#include "sparsedg/evaluation/noise_floor.h"
#include "sparsedg/pipeline/lambda_choice.h"

namespace sdg {

namespace {

// The vertex noise floor's medians and verdict (evaluation/noise_floor.h), what `info` says of a
// result: whether the 1% locality measures count the data's noise.
NoiseLevel noiseLevelOf(const PreparedSequence& prepared) {
    const NoiseFloor floor = vertexNoiseFloor(prepared);
    NoiseLevel level;
    if (floor.empty()) return level;
    level.medianNoise = floor.medianNoise;
    level.medianMotion = floor.medianMotion;
    level.medianRatio = floor.medianRatio;
    level.noisy = looksLikeCapture(floor);
    return level;
}

}  // namespace

Decomposition decomposePrepared(const PreparedSequence& prepared, const DecompositionSettings& settings,
                                const ProgressCallback& progress) {
    if (settings.lambdaChoice != LambdaChoice::Validation) {
        Decomposition result = solveDecomposition(prepared, settings, progress);
        result.noiseLevel = noiseLevelOf(prepared);
        return result;
    }
    ThreadScope threads(settings.threads);  // the candidates' fits too
    LambdaChoiceReport choice = chooseLambda(prepared, settings, progress);
    DecompositionSettings chosen = settings;
    chosen.lambdaChoice = LambdaChoice::Fixed;
    chosen.solver.lambda = choice.chosenLambda();
    Decomposition result = solveDecomposition(prepared, chosen, progress);
    result.settings.lambdaChoice = LambdaChoice::Validation;  // the result says how lambda came about
    result.lambdaChoice = std::move(choice);
    result.noiseLevel = noiseLevelOf(prepared);
    return result;
}

Decomposition decompose(const MeshSequence& sequence, const DecompositionSettings& settings,
                        const ProgressCallback& progress) {
    reportProgress(progress, {"preprocess", 1, 1, 0.0, {}});
    return decomposePrepared(prepareSequence(sequence, settings), settings, progress);
}

}  // namespace sdg
